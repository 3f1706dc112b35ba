#pragma once
// Policy results for the report's tests, written by the real writer
// (eval::write_results) so the report reads them with the real reader: a
// small grid of runs whose table cells and learning-curve points are easy
// to work out by hand (every run evaluates 20 episodes).
//
//   model dir   method               task / split        step: successes
//   ig_s0       CoTPC (infoground)   PickCube / seen     1000: 8, 2000: 15
//   ig_s1       CoTPC (infoground)   PickCube / seen     1000: 6, 2000: 13
//   ig_s0       CoTPC (infoground)   PickCube / unseen   2000: 11
//   vlm_s0      CoTPC (vlm-only)     PickCube / seen     2000: 10
//   bc_s0       BC                   PickCube / seen     1000: 4, 2000: 7
//   dt_s0       DT                   StackCube / seen    2000: 3
#include <filesystem>
#include <string>
#include <vector>

#include "eval/policy_results.h"

namespace ig::report_test {

inline eval::PolicyResults policy_run(const std::string& dir, const std::string& arch, const std::string& keys,
                                      int64_t seed, const std::string& task, const std::string& split, int64_t step,
                                      int successes) {
  eval::PolicyResults r;
  r.task = task;
  r.split = split;
  r.model = {dir, arch, keys, keys.empty() ? "" : "keys_" + keys + ".json", "cpu", seed, step};
  r.envs = 4;
  r.max_steps = 200;
  for (int i = 0; i < 20; ++i) {
    eval::EpisodeOutcome o;
    o.index = i;
    o.config.seed = 2000 + static_cast<uint64_t>(i);
    o.success = i < successes;
    o.first_success_step = o.success ? 50 + i : -1;
    o.steps = o.success ? 50 + i : 200;
    o.subtasks = {{"grasp", i < successes + 2}};
    r.episodes.push_back(o);
  }
  return r;
}

inline std::vector<eval::PolicyResults> policy_runs() {
  return {policy_run("ig_s0", "cotpc", "infoground", 0, "PickCube", "seen", 1000, 8),
          policy_run("ig_s0", "cotpc", "infoground", 0, "PickCube", "seen", 2000, 15),
          policy_run("ig_s1", "cotpc", "infoground", 1, "PickCube", "seen", 1000, 6),
          policy_run("ig_s1", "cotpc", "infoground", 1, "PickCube", "seen", 2000, 13),
          policy_run("ig_s0", "cotpc", "infoground", 0, "PickCube", "unseen", 2000, 11),
          policy_run("vlm_s0", "cotpc", "vlm-only", 0, "PickCube", "seen", 2000, 10),
          policy_run("bc_s0", "bc", "", 0, "PickCube", "seen", 1000, 4),
          policy_run("bc_s0", "bc", "", 0, "PickCube", "seen", 2000, 7),
          policy_run("dt_s0", "dt", "", 0, "StackCube", "seen", 2000, 3)};
}

// Writes policy_runs() into `dir` (results_<n>.json), returns the paths.
inline std::vector<std::string> write_policy_runs(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> paths;
  for (const auto& r : policy_runs()) {
    paths.push_back((dir / ("results_" + std::to_string(paths.size()) + ".json")).string());
    eval::write_results(paths.back(), r);
  }
  return paths;
}

}  // namespace ig::report_test
