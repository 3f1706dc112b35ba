// `infoground policy train`: a CoTPC, DT or BC policy from demonstrations
// and (CoTPC) a keys file, checkpointed and resumable (docs/policy.md).
#include <cstdio>

#include "cli/command.h"
#include "cli/command_group.h"
#include "core/error.h"
#include "core/files/output_claim.h"
#include "core/runtime.h"
#include "policy/training/policy_trainer.h"
#include "policy/training/training_data.h"
#include "policy/training/training_schedule.h"

namespace {

struct TrainArgs {
  std::string demos, keys, out, schedule = "reference";
  ig::policy::PolicyTrainOptions opt;
  int64_t steps = 0, batch = 0, warmup = 0, checkpoint_every = 0;
};

void run(TrainArgs a, const CLI::App& sub) {
  const auto& sched = ig::policy::training_schedule(a.schedule);
  auto& c = a.opt.config;
  // The schedule sets steps, batch, warm-up and checkpoint interval; a flag given explicitly wins.
  c.steps = sub.count("--steps") ? a.steps : sched.steps;
  c.batch = sub.count("--batch") ? a.batch : sched.batch;
  c.warmup_steps = sub.count("--warmup") ? a.warmup : sched.warmup;
  a.opt.checkpoint_every = sub.count("--checkpoint-every") ? a.checkpoint_every : sched.checkpoint_every;
  a.opt.schedule = sched.name;
  if (!ig::policy::is_arch(c.arch)) ig::fail("--arch", "unknown architecture '" + c.arch + "'; one of cotpc, dt, bc");
  if (c.uses_keys() && a.keys.empty()) ig::fail("--keys", "arch cotpc needs a keys file (infoground ground --out)");
  a.opt.out_dir = a.out;
  a.opt.threads = ig::num_threads();
  // Option values first, so a typo costs no data load.
  ig::policy::PolicyConfig probe = c;
  probe.state_dim = 1;
  probe.num_keys = c.uses_keys() ? 1 : 0;
  probe.max_timestep = 1;
  ig::policy::validate(probe);
  // One writer per model directory: a second `policy train` on the same
  // --out would interleave checkpoints. Claimed (.DIR.lock beside it) before
  // the data load; inputs are never the output.
  const bool all_states = a.keys == ig::policy::kAllStates;
  const ig::OutputClaim claim({{"--out", a.out}}, {{"--demos", a.demos}, {"--keys", all_states ? "" : a.keys}},
                              ig::OutputKind::directory);
  const auto data = ig::policy::load_training_data(a.demos, c.uses_keys() ? a.keys : "", a.opt.num_demos, a.opt.seed);
  const auto r = ig::policy::train_policy(data, a.opt);
  if (r.already_trained)
    std::printf("policy train: already trained (%lld steps in %.1f s of training, %.1f samples/s, action loss "
                "%.5f%s) -> %s\n",
                static_cast<long long>(r.steps), r.seconds, r.samples_per_second, r.last_action_loss,
                r.last_key_loss >= 0 ? (", key-state loss " + std::to_string(r.last_key_loss)).c_str() : "",
                a.out.c_str());
  else
    std::printf("policy train: %lld steps (from %lld) in %.1f s, %.1f samples/s, action loss %.5f%s -> %s\n",
                static_cast<long long>(r.steps), static_cast<long long>(r.start_step), r.seconds,
                r.samples_per_second, r.last_action_loss,
                r.last_key_loss >= 0 ? (", key-state loss " + std::to_string(r.last_key_loss)).c_str() : "",
                a.out.c_str());
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "policy", "Key-state-guided policies: train, evaluate, tabulate");
  auto a = std::make_shared<TrainArgs>();
  auto& c = a->opt.config;
  auto* sub = group->add_subcommand("train", "Train a CoTPC, DT or BC policy on demonstrations (and keys)");
  sub->add_option("--demos", a->demos, "demonstrations (.h5)")->required();
  sub->add_option("--keys", a->keys,
                  "key states (keys.json of any grounding method), or all-states (every state a key state, "
                  "the paper's All States); needed by cotpc");
  sub->add_option("--arch", c.arch, "cotpc, dt or bc")->capture_default_str();
  sub->add_option("--out", a->out, "model directory (checkpoints; an existing run there is resumed)")->required();
  std::string known;
  for (const auto& s : ig::policy::training_schedules()) known += (known.empty() ? "" : ", ") + s.name;
  sub->add_option("--schedule", a->schedule, "named schedule (" + known + "; docs/policy.md)")->capture_default_str();
  sub->add_option("--steps", a->steps, "iterations (default: the schedule's)");
  sub->add_option("--batch", a->batch, "windows per step (default: the schedule's)");
  sub->add_option("--warmup", a->warmup, "linear warm-up steps (default: the schedule's)");
  sub->add_option("--checkpoint-every", a->checkpoint_every, "steps between checkpoints (default: the schedule's)");
  sub->add_option("--seed", a->opt.seed, "seed: demo choice, initialisation, window sampling")->capture_default_str();
  sub->add_option("--num-demos", a->opt.num_demos, "demos to train on (a seeded choice; all if fewer)")
      ->capture_default_str();
  sub->add_option("--lr", c.lr, "AdamW learning rate")->capture_default_str();
  sub->add_option("--beta1", c.beta1, "AdamW beta1")->capture_default_str();
  sub->add_option("--beta2", c.beta2, "AdamW beta2")->capture_default_str();
  sub->add_option("--weight-decay", c.weight_decay, "AdamW weight decay (Linear weights only)")->capture_default_str();
  sub->add_option("--lr-floor", c.lr_floor, "cosine schedule floor, share of --lr")->capture_default_str();
  sub->add_option("--key-loss-weight", c.key_loss_weight, "weight of the key-state loss (cotpc)")->capture_default_str();
  sub->add_flag("--causal-action-loss", c.causal_action_loss,
                "cotpc, not the reference: the action loss only at steps the key-state cut-off has reached, so no "
                "target reads later steps through the key-state tokens (docs/policy.md, policy probe)");
  sub->add_flag("--key-gate", c.key_gate,
                "cotpc, not the reference: s/a tokens before the key-state cut-off do not see the key-state tokens, "
                "so no token reads later steps through them and every step keeps its action loss (docs/policy.md)");
  sub->add_option("--dropout", c.dropout, "dropout (embedding, attention, residual)")->capture_default_str();
  sub->add_option("--context", c.context, "window length in steps")->capture_default_str();
  sub->add_option("--embed", c.embed, "token width")->capture_default_str();
  sub->add_option("--layers", c.layers, "transformer blocks")->capture_default_str();
  sub->add_option("--heads", c.heads, "attention heads")->capture_default_str();
  sub->add_option("--key-state-layer", c.key_state_layer, "block whose outputs predict the key states")
      ->capture_default_str();
  sub->add_option("--bc-hidden", c.bc_hidden, "BC hidden widths")->capture_default_str()->delimiter(',');
  const CLI::App* self = sub;
  sub->callback([a, self] { run(*a, *self); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
