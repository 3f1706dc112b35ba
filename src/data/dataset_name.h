#pragma once
// ManiSkill2 names demonstration files trajectory.<obs_mode>.<control_mode>
// (+ .h5 / .json). We keep that convention (docs/format-demos.md):
//   trajectory.state.pd_joint_delta_pos   flat state obs only
//   trajectory.rgb.pd_joint_delta_pos     the same plus rendered frames
//                                         (traj_<id>/frames/<camera>)
#include <string>

namespace ig {

inline std::string demo_dataset_name(bool with_frames, const std::string& control_mode = "pd_joint_delta_pos") {
  return std::string("trajectory.") + (with_frames ? "rgb" : "state") + "." + control_mode;
}

// FILE.h5 -> FILE.json (the metadata file that belongs to a demo file).
std::string demo_json_path(const std::string& h5_path);

}  // namespace ig
