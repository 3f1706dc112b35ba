#pragma once
// One demonstration in ManiSkill2's layout (docs/formats.md, "Demo files").
// T = number of actions; observations and env states have T+1 rows (the
// reset state, then one after each action).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/array.h"

namespace ig {

struct Episode {
  int64_t episode_id = 0;
  int64_t episode_seed = 0;
  nlohmann::json reset_kwargs = nlohmann::json::object();  // JSON episodes[i].reset_kwargs
  nlohmann::json info = nlohmann::json::object();          // JSON episodes[i].info (final flags)
  std::string control_mode = "pd_joint_delta_pos";

  Array<float> actions;     // [T, A]
  Array<float> obs;         // [T+1, D] flat state observation; D = 0 when the file stores none
  Array<float> env_states;  // [T+1, E] full simulator state (replay)
  std::vector<uint8_t> success;  // [T]
  std::vector<float> rewards;    // [T] or empty
  // infos/<flag> [T] bool, one per task flag (is_grasped, success, ...).
  std::map<std::string, std::vector<uint8_t>> flags;
  // infos/phase [T] int32: the scripted expert's phase when action t was
  // chosen (empty for files not recorded by our experts). Phase names are in
  // the JSON's env_info.expert_phases.
  std::vector<int32_t> phase;
  std::string style;  // expert style name (JSON episodes[i].style), "" if unknown

  // Rendered frames [T+1, H, W, 3] uint8 RGB, top row first; empty unless
  // stored and requested. `camera` names the camera they were rendered from
  // (stored as traj_<id>/frames/<camera>).
  Array<uint8_t> frames;
  std::string camera = "base_camera";

  int64_t length() const { return actions.shape.empty() ? 0 : actions.shape[0]; }
};

}  // namespace ig
