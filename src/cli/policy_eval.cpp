// `infoground policy eval`: rollouts of a trained policy on a split, E
// environments stepped together (docs/policy.md), written as results.json.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/command.h"
#include "cli/command_group.h"
#include "core/error.h"
#include "core/files/output_claim.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "eval/eval_resume.h"
#include "eval/policy_results.h"
#include "eval/rollout.h"
#include "policy/checkpoint.h"
#include "policy/training/policy_trainer.h"
#include "policy/training/schedule_overrides.h"
#include "sim/world/splits.h"

namespace {

struct EvalArgs {
  std::string model, split = "seen", out;
  int64_t episodes = -1, checkpoint = -1;
  int envs = 25, max_steps = 200;
  uint64_t seed = 0;
};

// policy.md: seen = the training configurations (their reset seeds and
// kwargs, recorded in the model); unseen and zero-shot = the named splits
// (sim/world/splits.h) at the paper's sizes: 100 unseen (400 for peg), and for
// TurnFaucet 4 held-out models x 100 zero-shot.
std::vector<ig::sim::ResetConfig> split_configs(const nlohmann::json& meta, const std::string& task,
                                                const std::string& split, int64_t episodes, const std::string& dir) {
  const auto names = ig::sim::split_names(task);
  if (std::find(names.begin(), names.end(), split) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    ig::fail("--split", "unknown split '" + split + "' for " + task + " (known: " + known + ")");
  }
  if (split == "seen") {
    const auto& eps = meta.value("train_episodes", nlohmann::json::array());
    if (eps.empty()) ig::fail(dir, "train_episodes", "the model records no training configurations (needed by --split seen)");
    const int64_t n = episodes < 0 ? static_cast<int64_t>(eps.size()) : episodes;
    if (n > static_cast<int64_t>(eps.size()))
      ig::fail("--episodes", std::to_string(n) + " requested; the model was trained on " + std::to_string(eps.size()) +
                                 " configurations");
    std::vector<ig::sim::ResetConfig> c;
    for (int64_t i = 0; i < n; ++i) {
      const auto& e = eps[static_cast<size_t>(i)];
      if (!e.contains("seed") || !e["seed"].is_number_integer())
        ig::fail(dir, "train_episodes[" + std::to_string(i) + "].seed", "missing (the demos recorded no episode_seed)");
      c.push_back({e["seed"].get<uint64_t>(), e.value("reset_kwargs", nlohmann::json::object())});
    }
    return c;
  }
  int64_t n = episodes;
  if (n < 0) n = split == "zero-shot" ? 400 : ig::sim::default_split_size(task, split);
  return ig::sim::make_split(task, split, n).configs;
}

void run(const EvalArgs& a) {
  if (a.episodes == 0 || a.episodes < -1) ig::fail("--episodes", "must be >= 1");
  if (a.envs < 1) ig::fail("--envs", "must be >= 1");
  if (a.max_steps < 1) ig::fail("--max-steps", "must be >= 1");
  auto p = ig::policy::load_policy(a.model, a.checkpoint);
  const std::string task = p.meta.at("task").get<std::string>();
  const auto configs = split_configs(p.meta, task, a.split, a.episodes, a.model);
  // An unwritable --out, or a second eval writing it, fails now, not after the rollouts.
  const ig::OutputClaim claim({{"--out", a.out}}, {{"--model", a.model}});
  torch::manual_seed(a.seed);

  ig::eval::PolicyResults r;
  r.task = task;
  r.split = a.split;
  const auto& run_meta = p.meta.value("run", nlohmann::json::object());
  r.model.dir = a.model;
  r.model.arch = p.net->config().arch;
  r.model.keys_method = run_meta.value("keys_method", "");
  r.model.keys_file = run_meta.value("keys", "");
  r.model.keys_digest = p.meta.value("keys_digest", "");
  r.model.num_keys = p.net->config().num_keys;
  const auto& spec = p.meta.value("keys_concepts", nlohmann::json::object());
  r.model.keys_concepts = spec.value("path", "");
  r.model.concept_names = spec.value("names", std::vector<std::string>{});
  r.model.schedule = run_meta.value("schedule", "");
  r.model.overrides = ig::policy::schedule_overrides(p.net->config(), r.model.schedule,
                                                     run_meta.value("num_demos", ig::policy::PolicyTrainOptions{}.num_demos));
  r.model.train_seed = run_meta.value("seed", int64_t{0});
  r.model.step = p.meta.at("step").get<int64_t>();
  r.envs = a.envs;
  r.max_steps = a.max_steps;
  r.seed = a.seed;
  ig::eval::RolloutOptions ro;
  ro.envs = a.envs;
  ro.max_steps = a.max_steps;
  ro.threads = ig::num_threads();
  r.threads = ro.threads;
  // A killed run of this same job left its finished batches: continue after
  // them (eval/eval_resume.h).
  const nlohmann::json job = {{"checkpoint", p.meta}, {"split", a.split},  {"episodes", configs.size()},
                              {"envs", a.envs},       {"max_steps", a.max_steps}, {"seed", a.seed},
                              {"threads", ro.threads}};
  const std::string saved_path = ig::eval::resume_path_for(a.out);
  const auto saved = ig::eval::load_saved_episodes(saved_path, job, configs, a.envs);
  r.episodes = saved.episodes;
  const int64_t first = static_cast<int64_t>(saved.episodes.size());
  if (first > 0)
    std::printf("policy eval: continuing after episode %lld of %zu (saved by a stopped run)\n",
                static_cast<long long>(first), configs.size());
  ig::Progress progress("policy eval " + task + " " + a.split, static_cast<int64_t>(configs.size()), "ep");
  int64_t succeeded = 0;
  for (const auto& o : r.episodes) succeeded += o.success ? 1 : 0;
  progress.advance(first);
  const std::vector<ig::sim::ResetConfig> rest(configs.begin() + first, configs.end());
  ig::eval::RolloutTiming timing;
  ig::eval::run_rollouts(*p.net, task, rest, ro, &timing, [&](const ig::eval::EpisodeOutcome& o) {
    r.episodes.push_back(o);
    r.episodes.back().index += first;
    succeeded += o.success ? 1 : 0;
    const size_t done = r.episodes.size();
    if (done % static_cast<size_t>(a.envs) == 0 && done < configs.size()) {
      ig::eval::PolicyResults so_far = r;  // with the time its episodes took
      so_far.timing = timing;            // this run's, up to this batch (eval/rollout.h)
      so_far.timing += saved.timing;
      ig::eval::save_episodes(saved_path, job, so_far);
    }
    char note[64];
    std::snprintf(note, sizeof note, "success %.1f%%", 100.0 * static_cast<double>(succeeded) / static_cast<double>(done));
    progress.set_note(note);
    progress.advance();
  });
  progress.finish();
  r.timing = timing;
  r.timing += saved.timing;
  ig::eval::write_results(a.out, r);
  std::error_code ec;
  std::filesystem::remove(saved_path, ec);
  std::string subs;
  for (const auto& [name, rate] : r.subtask_rates()) {
    char b[64];
    std::snprintf(b, sizeof b, ", %s %.1f%%", name.c_str(), 100.0 * rate);
    subs += b;
  }
  const double t = std::max(1e-9, r.timing.seconds);
  std::printf("policy eval: %s %s, %s step %lld: success %.1f%% (%lld/%zu)%s; %.2f episodes/s (network %.0f%%, "
              "physics %.0f%% of %.1f s) -> %s\n",
              task.c_str(), a.split.c_str(), r.model.arch.c_str(), static_cast<long long>(r.model.step),
              100.0 * r.success_rate(), static_cast<long long>(succeeded), r.episodes.size(), subs.c_str(),
              static_cast<double>(r.episodes.size()) / t, 100.0 * r.timing.network_seconds / t,
              100.0 * r.timing.physics_seconds / t, r.timing.seconds, a.out.c_str());
}

void setup(CLI::App& app) {
  auto* group = ig::cli::command_group(app, "policy", "Key-state-guided policies: train, evaluate, tabulate");
  auto a = std::make_shared<EvalArgs>();
  auto* sub = group->add_subcommand("eval", "Roll out a trained policy on a split and write results.json");
  sub->add_option("--model", a->model, "model directory (policy train --out)")->required();
  sub->add_option("--split", a->split, "seen, unseen or zero-shot (TurnFaucet)")->capture_default_str();
  sub->add_option("--episodes", a->episodes, "episodes (default: the split's size in the paper's protocol)");
  sub->add_option("--envs", a->envs, "environments stepped together")->capture_default_str();
  sub->add_option("--max-steps", a->max_steps, "control steps per episode")->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of torch's generator (rollouts are deterministic)")->capture_default_str();
  sub->add_option("--checkpoint", a->checkpoint, "checkpoint step (default: the newest)");
  sub->add_option("--out", a->out, "results file (.json)")->required();
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
