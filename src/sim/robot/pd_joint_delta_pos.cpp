#include "sim/robot/pd_joint_delta_pos.h"

#include <algorithm>

namespace ig::sim {

double PdJointDeltaPos::gripper_target(double a) {
  a = std::clamp(a, -1.0, 1.0);
  return kGripperLow + (a + 1.0) * 0.5 * (kGripperHigh - kGripperLow);
}

void PdJointDeltaPos::set_targets(const PandaRobot& robot, mjData* d, const float* action) {
  for (int i = 0; i < panda::kArmDof; ++i) {
    double a = std::clamp(static_cast<double>(action[i]), -1.0, 1.0);
    d->ctrl[robot.actuator[i]] = d->qpos[robot.qpos_adr[i]] + kArmDelta * a;
  }
  double g = gripper_target(action[panda::kArmDof]);
  for (int i = panda::kArmDof; i < panda::kDof; ++i) d->ctrl[robot.actuator[i]] = g;
}

}  // namespace ig::sim
