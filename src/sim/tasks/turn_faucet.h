#pragma once
// TurnFaucet-v0 (ManiSkill2): turn a faucet's handle from its lower limit
// past q_min + 0.9 (q_max - q_min). Faucets are the procedural models of
// sim/tasks/faucet_models.h, chosen by reset_kwargs.model_id or, without one, by
// the seed (faucet_model_for_seed). Flags: is_contacted (a finger touches
// the handle), success. The 43-D observation (docs/tasks-peg-faucet.md):
// agent 25, tcp_pose 7, target_angle_diff 1, target_joint_axis 3,
// target_link_pos 3 (handle centre of mass at reset), curr_target_link_pos 3
// (now), angle_dist 1 (target - current angle).
//
// Each model has its own geometry, so reset() recompiles the scene
// (MujocoEnv::rebuild). Replay: reset(seed, reset_kwargs) first, then
// set_state; the episode's start values live in the task state.
// Cameras: base_camera, side_camera, and faucet_camera (a close view).
#include <array>

#include "sim/tasks/faucet_models.h"
#include "sim/world/mujoco_env.h"

namespace ig::sim {

class TurnFaucet : public MujocoEnv {
 public:
  static constexpr double kTargetFraction = 0.9;
  // Faucet xy ~ U(+-0.05) around (kCenterX, 0): ManiSkill2 centres it at the
  // origin; ours sit 0.1 m further out so that the tall models clear the
  // hand at its start pose (TCP about (0, 0, 0.18)).
  static constexpr double kCenterX = 0.1;

  TurnFaucet();
  std::string task() const override { return "TurnFaucet"; }
  int obs_dim() const override { return 43; }
  // reset_kwargs: model_id (unknown id -> ig::Error listing the known ones).
  void reset(uint64_t seed, const nlohmann::json& reset_kwargs = nlohmann::json::object()) override;
  std::vector<float> observation() const override;
  std::map<std::string, bool> evaluate() const override;

  const FaucetModel& faucet() const { return *faucet_; }
  double current_angle() const;
  double target_angle() const { return target_angle_; }
  // World axis of the handle joint (unit), a point on it, the handle's grip
  // point and the handle body id, for experts.
  std::array<double, 3> joint_axis() const;
  std::array<double, 3> joint_anchor() const;
  std::array<double, 3> grip_pos() const;
  std::array<double, 3> handle_com() const;
  int handle_body() const { return handle_; }
  bool finger_touches_handle() const;

 protected:
  // target_angle_diff, target_joint_axis 3, target_link_pos 3 (values fixed
  // at reset), so set_state alone restores the observation.
  int task_state_dim() const override { return 7; }
  void write_task_state(float* out) const override;
  void read_task_state(const float* in) override;

 private:
  void find_ids();
  const FaucetModel* faucet_ = nullptr;
  int joint_ = -1, qadr_ = -1, handle_ = -1, grip_site_ = -1;
  double target_angle_ = 0, target_angle_diff_ = 0;
  std::array<double, 3> target_joint_axis_{}, target_link_pos_{};
};

}  // namespace ig::sim
