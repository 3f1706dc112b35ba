#pragma once
// The resumable state of a `policy eval` run (docs/reliability.md, "Kill
// and resume"). After each batch of E episodes the outcomes so far are
// written atomically to .NAME.resume.json beside the results file, with the
// job that produced them (the checkpoint's metadata, which holds its
// weights' digest, and every option that changes an outcome). The same
// command run again after a kill continues at the next batch. A batch's
// outcomes depend only on its configurations, the weights and the thread
// count (eval/rollout.h), and the batches start at the same episodes, so the
// continued run's episodes equal an uninterrupted run's.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/policy_results.h"

namespace ig::eval {

// ".NAME.resume.json" beside NAME.
std::string resume_path_for(const std::string& results_path);

struct SavedEpisodes {
  std::vector<EpisodeOutcome> episodes;  // the first episodes of the job, in order
  RolloutTiming timing;                  // the time they took
};

// What a killed run of `job` saved at `path`: nothing when there is no file,
// when it is for another job, or when it does not hold whole batches of
// `configs` (each saved episode must be the configuration at its index).
SavedEpisodes load_saved_episodes(const std::string& path, const nlohmann::json& job,
                                  const std::vector<sim::ResetConfig>& configs, int64_t batch);

void save_episodes(const std::string& path, const nlohmann::json& job, const PolicyResults& so_far);  // atomic

}  // namespace ig::eval
