#pragma once
// Batched rollouts: E environments stepped together, one batched forward
// of the policy per step (policy.md, Evaluation). Each environment keeps
// the reference's online context: the last `context` states and the
// actions the policy predicted between them (unclipped; the controller
// clips), and t = 0 until the context is full, then +1 per step.
//
// Success and sub-task flags count if true at any step within max_steps.
// Once an episode's success and every sub-task have been seen its outcome
// cannot change, so it leaves the batch (neither stepped nor forwarded);
// the outcome is the same as running it to max_steps.
// Physics runs on `threads` threads (environments are independent), and so
// does the forward, its rows split in `threads` chunks
// (policy/training/data_parallel.h): results depend on the thread count, not timing.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "policy/model/policy_network.h"
#include "sim/world/splits.h"

namespace ig::eval {

struct RolloutOptions {
  int envs = 25;
  int max_steps = 200;
  int threads = 1;
  bool stop_when_decided = true;  // false: every episode runs max_steps (same outcomes, slower)
};

struct EpisodeOutcome {
  int64_t index = 0;                 // position in the configuration list
  sim::ResetConfig config;
  bool success = false;
  int64_t first_success_step = -1;   // 1-based control step of the first success, -1 if none
  int64_t steps = 0;                 // control steps run (fewer than max_steps once decided)
  std::map<std::string, bool> subtasks;
};

struct RolloutTiming {
  double seconds = 0, network_seconds = 0, physics_seconds = 0;
  int64_t forwards = 0, env_steps = 0;
  RolloutTiming& operator+=(const RolloutTiming& o) {
    seconds += o.seconds, network_seconds += o.network_seconds, physics_seconds += o.physics_seconds;
    forwards += o.forwards, env_steps += o.env_steps;
    return *this;
  }
};

// Runs every configuration in batches of E (configs[0..E), [E..2E), ...);
// `on_episode` (may be empty) is called as each episode finishes, in index
// order within a batch, and `timing` already holds the time up to the end
// of that batch. Outcomes of a batch depend only on its configurations, so
// running configs[kE..] continues a run stopped after k batches
// (eval/eval_resume.h).
std::vector<EpisodeOutcome> run_rollouts(policy::PolicyNetwork& net, const std::string& task,
                                         const std::vector<sim::ResetConfig>& configs, const RolloutOptions& opt,
                                         RolloutTiming* timing = nullptr,
                                         const std::function<void(const EpisodeOutcome&)>& on_episode = {});

}  // namespace ig::eval
