#pragma once
// results.json, the output of `policy eval` (docs/format-policy.md): one
// model checkpoint on one split, every episode's outcome and the summary.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/rollout.h"

namespace ig::eval {

constexpr int kResultsVersion = 1;

struct ModelInfo {
  std::string dir, arch, keys_method, keys_file, schedule;
  int64_t train_seed = 0, step = 0;
  int64_t num_keys = 0;  // key-state tokens (cotpc); 0 for dt and bc, and in results written before the field
  // The concept spec the keys came from: its path and K descriptions (empty
  // for dt, bc, all-states and in results written before the fields).
  std::string keys_concepts;
  std::vector<std::string> concept_names;
  // key_indices_digest of the keys trained on (ground/keys_file.h): empty
  // for dt, bc, all-states and in results of models trained before the field.
  std::string keys_digest;
  // Hyperparameters the run set away from its schedule, "<flag> <value>"
  // (policy/training/schedule_overrides.h): empty for a run of the schedule
  // as named, and in results written before the field (2026-12-24).
  std::vector<std::string> overrides;
};

struct PolicyResults {
  std::string task, split;
  ModelInfo model;
  int64_t envs = 0, max_steps = 0;
  uint64_t seed = 0;
  // LibTorch threads of the rollouts' forwards: another count sums floats in
  // another order, so an episode near a decision can end otherwise (0: not
  // recorded, results written before 2026-12-24).
  int64_t threads = 0;
  std::vector<EpisodeOutcome> episodes;
  RolloutTiming timing;  // not part of the outcome: differs between runs

  double success_rate() const;
  std::map<std::string, double> subtask_rates() const;
};

nlohmann::json to_json(const PolicyResults& r);
PolicyResults results_from_json(const nlohmann::json& j, const std::string& where);
void write_results(const std::string& path, const PolicyResults& r);  // atomic
PolicyResults read_results(const std::string& path);                  // errors name file and field

}  // namespace ig::eval
