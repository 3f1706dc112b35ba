#pragma once
// Grounded key states, the output of every grounding method (KSL-Net and
// the baselines alike): keys.json (docs/format-keys.md).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ig {

struct KeyState {
  int64_t index = 0;         // obs index in [0, length] at the trajectory's own length
  double probability = 1.0;  // method's confidence in [0,1]: KSL-Net p_k[index]; see format-keys.md per baseline
};

struct TrajectoryKeys {
  int64_t episode_id = 0;     // JSON episodes[i].episode_id of the demo file
  int64_t length = 0;         // T_i: number of actions (so obs indices run 0..T_i)
  std::vector<KeyState> keys; // K entries, concept order
};

struct Keys {
  static constexpr int kVersion = 1;
  std::string method;            // "infoground", "vlm-only", "clip-threshold", "awe", ...
  nlohmann::json parameters = nlohmann::json::object();  // every parameter used, incl. seed
  std::string task;              // e.g. "PickCube"
  std::string demos;             // demo file path
  std::string concepts;          // concept spec path
  std::string scores;            // scores file path ("" if the method used none)
  std::vector<std::string> concept_names;  // K descriptions, concept order
  std::vector<TrajectoryKeys> trajectories; // N, demo-file order

  int64_t N() const { return static_cast<int64_t>(trajectories.size()); }
  int K() const { return static_cast<int>(concept_names.size()); }
};

// Structure checks: K keys per trajectory, indices in [0, length],
// probabilities finite in [0,1]. `where` names the file.
void validate_keys(const Keys& k, const std::string& where);

nlohmann::json to_json(const Keys& k);
Keys keys_from_json(const nlohmann::json& j, const std::string& where);
void write_keys(const std::string& path, const Keys& k);  // atomic; validates first
Keys read_keys(const std::string& path);                   // throws ig::Error naming file and field

// Eight hex digits (CRC-32) of every trajectory's episode id and key indices,
// in file order: what a policy trains on, so two keys files with the same
// digest give the same key-state targets whatever their paths, methods'
// parameters or probabilities. Policies record it (policy train) and tables
// can tell runs on different key states apart by it (policy table --split-keys).
std::string key_indices_digest(const Keys& k);

}  // namespace ig
