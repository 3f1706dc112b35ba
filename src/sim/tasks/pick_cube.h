#pragma once
// PickCube-v0 (ManiSkill2): pick up a 4 cm cube and move it to a goal
// position in the air. Randomisation, success and observation as in
// ManiSkill2 (docs/sim.md).
#include <array>
#include <random>

#include "sim/world/mujoco_env.h"

namespace ig::sim {

class PickCube : public MujocoEnv {
 public:
  static constexpr double kHalfSize = 0.02;
  static constexpr double kGoalThresh = 0.025;
  static constexpr double kMinGoalDist = 0.05;
  static constexpr double kGraspMaxAngle = 30.0;

  PickCube();
  std::string task() const override { return "PickCube"; }
  int obs_dim() const override { return 51; }
  void reset(uint64_t seed, const nlohmann::json& reset_kwargs = nlohmann::json::object()) override;
  std::vector<float> observation() const override;
  std::map<std::string, bool> evaluate() const override;

  int cube_body() const { return cube_; }
  std::array<double, 3> goal() const { return goal_; }

 protected:
  int task_state_dim() const override { return 3; }
  void write_task_state(float* out) const override;
  void read_task_state(const float* in) override;

 private:
  void show_goal();
  int cube_ = -1, goal_mocap_ = -1;
  std::array<double, 3> goal_{};
};

}  // namespace ig::sim
