#pragma once
// Differential inverse kinematics for the Panda's TCP on MuJoCo Jacobians
// (mj_jacSite): damped least squares on the 6-D pose error (position and
// orientation), with a null-space pull toward the rest posture so the
// redundant 7th DoF stays away from its limits. Task-independent.
#include <array>

#include <mujoco/mujoco.h>

#include "sim/robot/panda_robot.h"

namespace ig::sim {

struct IkLimits {
  double max_lin = 0.02;   // m per call: the position error is capped to this
  double max_ang = 0.15;   // rad per call: the orientation error is capped to this
  double damping = 0.05;   // DLS damping lambda
  double null_gain = 0.02; // fraction of (rest - q) pulled in the null space
  // Non-zero: rotation about this world axis is left free (neither
  // corrected nor held), e.g. tilting the hand about the fingers' closing
  // axis to reach a little further while the pads stay parallel.
  std::array<double, 3> free_rot_axis{0, 0, 0};
};

// Joint deltas (rad, 7 arm joints) that move the TCP toward target_pos
// with the hand at target_quat (wxyz). Needs positions computed for the
// current state (mj_fwdPosition / MujocoEnv::forward).
std::array<double, 7> ik_step(const mjModel* m, const mjData* d, const PandaRobot& robot, const double target_pos[3],
                              const double target_quat[4], const IkLimits& lim);

// Hand orientation pointing straight down with the hand's x axis at `yaw`
// (rad) about world z: Rz(yaw) * Rx(pi). The fingers then close along the
// world direction yaw - pi/2.
std::array<double, 4> top_down_quat(double yaw);
// Yaw of the hand's x axis projected on the table plane.
double hand_yaw(const mjData* d, const PandaRobot& robot);
// Wrap an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace ig::sim
