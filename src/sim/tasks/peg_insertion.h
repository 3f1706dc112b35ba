#pragma once
// PegInsertionSide-v0 (ManiSkill2): pick up a box peg lying on the table and
// insert it sideways into the square hole of a box (3 mm clearance) until
// its head is half-way in. Geometry in sim/tasks/peg_geometry.h; randomisation,
// flags and the 50-D observation in docs/tasks-peg-faucet.md.
//
// The peg and hole sizes are drawn per episode, so reset() recompiles the
// scene (MujocoEnv::rebuild). Replay: reset(seed, reset_kwargs) first, then
// set_state; the box pose lives in the model, not in env_states.
#include <array>

#include "sim/world/mujoco_env.h"
#include "sim/tasks/peg_geometry.h"

namespace ig::sim {

class PegInsertionSide : public MujocoEnv {
 public:
  static constexpr double kGraspMaxAngle = 20.0;   // ManiSkill2 check_grasp for the peg
  static constexpr double kPreInsertDist = 0.01;   // head and centre within 1 cm of the hole axis
  static constexpr double kSuccessDepth = -0.015;  // head x in the hole frame (origin mid-depth)

  PegInsertionSide();
  std::string task() const override { return "PegInsertionSide"; }
  int obs_dim() const override { return 50; }
  // reset_kwargs: peg_half_length, peg_radius, hole_clearance override the
  // seeded draw (the draw still happens, so the rest of the scene is the
  // seed's); impossible sizes -> ig::Error.
  void reset(uint64_t seed, const nlohmann::json& reset_kwargs = nlohmann::json::object()) override;
  std::vector<float> observation() const override;
  // Rebuilds the scene for a peg and hole drawn elsewhere, with the box at a
  // given world pose (xyz + quat wxyz): recorded ManiSkill3 states, whose box
  // is a kinematic actor with its pose in env_states. The peg and the robot
  // are left for set_state to place.
  void build_recorded(const PegSize& size, std::array<double, 2> center, const std::array<double, 7>& box_pose);
  // is_grasped, pre_inserted (grasped and aligned_with_hole), success.
  std::map<std::string, bool> evaluate() const override;

  const PegSize& size() const { return size_; }
  int peg_body() const { return peg_; }
  std::array<double, 7> peg_pose() const { return body_pose(peg_); }
  std::array<double, 3> peg_head_pos() const;
  // World pose of the hole frame: x along the hole (into the box), origin
  // on the hole axis at the box's mid-depth.
  std::array<double, 7> hole_pose() const;
  // The peg's head and centre both within kPreInsertDist of the hole axis.
  bool aligned_with_hole() const;
  // p expressed in the hole frame.
  std::array<double, 3> in_hole_frame(const std::array<double, 3>& p) const;

 private:
  PegSize size_;
  int peg_ = -1, peg_head_site_ = -1, hole_site_ = -1;
  void find_ids();
};

}  // namespace ig::sim
