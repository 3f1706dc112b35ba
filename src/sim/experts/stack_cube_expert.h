#pragma once
// Scripted StackCube expert. Phases (each named for the state reached on
// entering it): start -> above_A -> aligned_A (fingers around A) ->
// grasped_A -> lifted_A (A clear of B's height) -> above_B (A hovering
// over B) -> A_on_B (A lowered onto B) -> released (fingers open; retreat
// upward until A rests on B, static and not grasped).
#include "sim/experts/expert_policy.h"
#include "sim/tasks/stack_cube.h"

namespace ig::sim {

class StackCubeExpert : public ExpertPolicy {
 public:
  StackCubeExpert(StackCube& env, const ExpertStyle& style, uint64_t seed);
  std::vector<std::string> phase_names() const override { return names(); }
  static std::vector<std::string> names();

 protected:
  bool phase_done(int phase) override;
  void phase_action(int phase, float action[8]) override;

 private:
  StackCube& task_;
  double grasp_yaw_ = 0;
  std::array<double, 3> grasp_point_{}, release_point_{};
  double lift_z_ = 0;
  bool via_passed_ = false;
};

}  // namespace ig::sim
