#pragma once
// What a policy trains on: a seeded choice of demonstrations (500 by
// default, as the reference) and, for CoTPC, the key states of each: the
// observations at the indices a keys file (any grounding method's
// keys.json) names. A keys file that does not describe these demos (another
// trajectory count, episode ids or lengths) is an ig::Error. Instead of a
// file, kAllStates makes every state a key state (the paper's "All States",
// Table 3): K is the longest chosen trajectory's T+1, and key k of a
// trajectory is obs[min(k, T)], so a shorter one repeats its final state,
// as the reference's keys repeat the last obs when a flag never fires.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/array.h"

namespace ig::policy {

// The --keys value that selects every state as a key state, not a file.
inline constexpr const char* kAllStates = "all-states";

struct PolicyDemo {
  int64_t file_index = 0;  // position in the demo file
  int64_t episode_id = 0, episode_seed = 0;
  nlohmann::json reset_kwargs = nlohmann::json::object();
  Array<float> obs;      // [T+1, S]
  Array<float> actions;  // [T, A]
  std::vector<int64_t> key_indices;  // K obs indices (empty without keys)
  Array<float> key_states;           // [K, S]: obs rows at key_indices

  int64_t length() const { return actions.shape.empty() ? 0 : actions.dim(0); }  // T
};

struct TrainingData {
  std::string task, env_id, demos_path, keys_path, keys_method;
  // The concept spec the keys were grounded from (the keys file's `concepts`
  // path and its K descriptions; empty without a keys file and for
  // all-states): tables tell keys from different specs apart by them.
  std::string keys_concepts;
  std::vector<std::string> keys_concept_names;
  // key_indices_digest of the keys file (empty without one and for
  // all-states): a resumed run must train on the same key states.
  std::string keys_digest;
  int64_t demos_in_file = 0;
  int64_t state_dim = 0, action_dim = 0, num_keys = 0;
  int64_t max_obs = 0;  // longest trajectory in obs (T+1), over the chosen demos
  std::vector<PolicyDemo> demos;  // the chosen ones, in choice order
};

// Indices of `num` of `total` episodes (all of them if num >= total, in
// file order), chosen by a seeded permutation. With group labels (TurnFaucet:
// the faucet model of each episode; empty otherwise) the choice is balanced:
// num / G from each of the G groups (the first num % G groups in name order
// take one more), as the reference takes 50 of each of its 10 faucet blocks.
std::vector<int64_t> choose_demos(int64_t total, int64_t num, uint64_t seed, const std::vector<std::string>& groups);

// Loads the demo file, chooses num_demos of it with `seed`, and, if
// keys_path is non-empty, reads the keys (or, for kAllStates, takes every
// state), checks them against the whole demo file and gathers the key
// states. Errors name the file and field.
TrainingData load_training_data(const std::string& demos_path, const std::string& keys_path, int64_t num_demos,
                                uint64_t seed);

}  // namespace ig::policy
