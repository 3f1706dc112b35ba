#pragma once
// Scripted PickCube expert. Phases (each named for the state reached on
// entering it): start -> above_cube (TCP above the cube, yaw aligned) ->
// aligned (descended, fingers around the cube) -> grasped (closed,
// is_grasped) -> lifted (cube raised) -> at_goal (cube at the goal; hold
// still until the robot is static).
#include "sim/experts/expert_policy.h"
#include "sim/tasks/pick_cube.h"

namespace ig::sim {

class PickCubeExpert : public ExpertPolicy {
 public:
  PickCubeExpert(PickCube& env, const ExpertStyle& style, uint64_t seed);
  std::vector<std::string> phase_names() const override { return names(); }
  static std::vector<std::string> names();

 protected:
  bool phase_done(int phase) override;
  void phase_action(int phase, float action[8]) override;

 private:
  std::array<double, 3> carry_target();  // where the cube should go next
  PickCube& task_;
  double grasp_yaw_ = 0;
  std::array<double, 3> grasp_point_{};
  double lift_z_ = 0;
  bool via_passed_ = false;
};

}  // namespace ig::sim
