// `infoground policy probe`: how much a trained CoTPC policy's fit to its
// demos rests on what its key-state tokens see after the step being acted
// (policy/training/cutoff_probe.h). No rollouts: teacher-forced, seconds.
#include <cstdio>

#include "cli/command.h"
#include "cli/command_group.h"
#include "core/error.h"
#include "core/runtime.h"
#include "policy/checkpoint.h"
#include "policy/training/cutoff_probe.h"
#include "policy/training/policy_trainer.h"
#include "policy/training/training_data.h"

namespace {

struct ProbeArgs {
  std::string model, demos, keys;
  int64_t checkpoint = -1, windows = 256;
  uint64_t seed = 0;
  bool json = false;
};

void run(const ProbeArgs& a) {
  if (a.windows < 1) ig::fail("--windows", "must be >= 1");
  auto p = ig::policy::load_policy(a.model, a.checkpoint);
  const auto& cfg = p.net->config();
  if (!cfg.is_transformer())
    ig::fail("--model", a.model + " is arch " + cfg.arch + ": no windows or key-state tokens to probe (cotpc or dt)");
  // The demos (and keys) it trained on, chosen as training chose them.
  const auto& run_meta = p.meta.value("run", nlohmann::json::object());
  const std::string demos = a.demos.empty() ? run_meta.value("demos", "") : a.demos;
  const std::string keys = !cfg.uses_keys() ? "" : a.keys.empty() ? run_meta.value("keys", "") : a.keys;
  if (demos.empty()) ig::fail(a.model, "run.demos", "the model records no demos file (give --demos)");
  const auto data = ig::policy::load_training_data(
      demos, keys, run_meta.value("num_demos", ig::policy::PolicyTrainOptions{}.num_demos), run_meta.value("seed", 0));
  if (data.state_dim != cfg.state_dim || (cfg.uses_keys() && data.num_keys != cfg.num_keys))
    ig::fail("--demos", demos + ": state size " + std::to_string(data.state_dim) + " and K " +
                            std::to_string(data.num_keys) + " are not the model's (" + std::to_string(cfg.state_dim) +
                            ", K " + std::to_string(cfg.num_keys) + ")");
  const auto r = ig::policy::probe_key_cutoff(*p.net, data, a.windows, a.seed);
  const long long step = p.meta.at("step").get<long long>();
  if (a.json) {
    const nlohmann::json j = {{"model", a.model},          {"arch", cfg.arch},
                              {"task", data.task},         {"step", step},
                              {"windows", r.windows},      {"steps", r.steps},
                              {"whole_window", r.whole_window}, {"training_cutoffs", r.training_cutoffs},
                              {"causal", r.causal}};
    std::printf("%s\n", j.dump(1).c_str());
    return;
  }
  std::printf("policy probe: %s on %s, step %lld, %lld windows (%lld steps): action MSE x 1e-5 with key-state tokens "
              "seeing the whole window %.2f, the training cut-offs %.2f, nothing after the step (a rollout's view) "
              "%.2f: causal / training %.2fx\n",
              cfg.arch.c_str(), data.task.c_str(), step, static_cast<long long>(r.windows),
              static_cast<long long>(r.steps), 1e5 * r.whole_window, 1e5 * r.training_cutoffs, 1e5 * r.causal,
              r.causal / std::max(1e-30, r.training_cutoffs));
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "policy", "Key-state-guided policies: train, evaluate, tabulate");
  auto a = std::make_shared<ProbeArgs>();
  auto* sub = group->add_subcommand(
      "probe", "Teacher-forced action error of a transformer policy with and without its key-state tokens' view "
               "of later steps (training's masks against a rollout's)");
  sub->add_option("--model", a->model, "model directory (policy train --out)")->required();
  sub->add_option("--checkpoint", a->checkpoint, "checkpoint step (default: the newest)");
  sub->add_option("--demos", a->demos, "demos (default: the ones it trained on, from its checkpoint)");
  sub->add_option("--keys", a->keys, "keys (cotpc; default: the ones it trained on)");
  sub->add_option("--windows", a->windows, "training windows drawn")->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of the window draw")->capture_default_str();
  sub->add_flag("--json", a->json, "print the figures as JSON");
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
