#pragma once
// StackCube-v0 (ManiSkill2): pick up the red cube A and place it on the
// green cube B, then let go. Randomisation, success and observation as in
// ManiSkill2 (docs/sim.md).
#include <random>

#include "sim/world/mujoco_env.h"

namespace ig::sim {

class StackCube : public MujocoEnv {
 public:
  static constexpr double kHalfSize = 0.02;
  static constexpr double kGraspMaxAngle = 85.0;
  // A is on B: |xy offset| <= |half_size_xy| + 0.005, |dz - 2 half| <= 0.005.
  static constexpr double kXyThresh = 0.0282842712474619 + 0.005;
  static constexpr double kZThresh = 0.005;
  // ManiSkill2 check_actor_static defaults.
  static constexpr double kStaticLin = 1e-3, kStaticAng = 1e-2;

  StackCube();
  std::string task() const override { return "StackCube"; }
  int obs_dim() const override { return 55; }
  void reset(uint64_t seed, const nlohmann::json& reset_kwargs = nlohmann::json::object()) override;
  std::vector<float> observation() const override;
  std::map<std::string, bool> evaluate() const override;

  int cube_a() const { return cube_a_; }
  int cube_b() const { return cube_b_; }

 private:
  int cube_a_ = -1, cube_b_ = -1;
};

}  // namespace ig::sim
