#pragma once
// ManiSkill2's pd_joint_delta_pos controller for the Panda: an 8-D action
// clipped to [-1, 1]. Arm: target = current qpos + 0.1 * a (rad), taken at
// the start of the control step (not the previous target). Gripper: an
// absolute finger target mapped linearly from [-1, 1] to [-0.01, 0.04] m,
// the same for both fingers; the negative end squeezes a held object.
#include <mujoco/mujoco.h>

#include "sim/robot/panda_robot.h"

namespace ig::sim {

struct PdJointDeltaPos {
  static constexpr int kActionDim = 8;
  static constexpr double kArmDelta = 0.1;
  static constexpr double kGripperLow = -0.01, kGripperHigh = 0.04;
  static constexpr int kSubsteps = 25;  // 500 Hz physics, 20 Hz control

  // Writes the servo targets into d->ctrl.
  static void set_targets(const PandaRobot& robot, mjData* d, const float* action);
  // The finger target a gripper action value maps to.
  static double gripper_target(double a);
};

}  // namespace ig::sim
