#pragma once
// Evaluation splits (docs/splits.md): a named, reproducible list of reset
// configurations (seed + reset_kwargs) per task.
//   seen      seeds 0, 1, ... : the configurations the training demos are
//             generated from (`demos generate --seed 0`), reset_kwargs as the
//             task draws them (TurnFaucet names its training model).
//   unseen    seeds 2000, 2001, ... (disjoint from seen); PegInsertionSide
//             also gets peg/hole sizes outside the training ranges.
//   zero-shot TurnFaucet only: seeds 3000, ... on the held-out faucet models.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ig::sim {

struct ResetConfig {
  uint64_t seed = 0;
  nlohmann::json reset_kwargs = nlohmann::json::object();
};

struct Split {
  std::string task, name, description;
  std::vector<ResetConfig> configs;
};

// Tasks with splits and the split names each offers.
std::vector<std::string> split_tasks();
std::vector<std::string> split_names(const std::string& task);
// Default sizes (method.md §4): seen 500, unseen 100 (400 for peg),
// zero-shot 100.
int64_t default_split_size(const std::string& task, const std::string& name);
// The first `count` configurations of the split (count < 0: its default
// size). Unknown task or split, or a count outside [1, the split's seed
// range] -> ig::Error with one line naming the field.
Split make_split(const std::string& task, const std::string& name, int64_t count = -1);

// First seed and the number of seeds of each split's range.
struct SeedRange {
  uint64_t first;
  int64_t size;
};
SeedRange split_seed_range(const std::string& task, const std::string& name);

// PegInsertionSide unseen sizes, outside ManiSkill2's training ranges:
// half-length from U(0.060, 0.075) or U(0.125, 0.140), radius from
// U(0.012, 0.015) or U(0.025, 0.028), each side with probability 1/2, drawn
// from the seed alone (portable generator, same on every platform).
nlohmann::json unseen_peg_kwargs(uint64_t seed);

}  // namespace ig::sim
