#pragma once
// ManiSkill2's check_grasp: an object is grasped when BOTH fingers touch
// it and, on each finger, the net contact force from the object points
// within max_angle of that finger's opening direction (the object pushes
// the finger open) and exceeds a small threshold. ManiSkill2 thresholds
// the contact impulse at 1e-6 N s per 1/500 s step, i.e. 5e-4 N.
#include <array>

#include <mujoco/mujoco.h>

#include "sim/robot/panda_robot.h"

namespace ig::sim {

constexpr double kGraspMinForce = 5e-4;  // N

// Net contact force (world frame) that body `object` exerts on each
// finger (left, right), from the current d->contact / efc_force.
std::array<std::array<double, 3>, 2> finger_contact_forces(const mjModel* m, const mjData* d,
                                                            const PandaRobot& robot, int object_body);

bool is_grasped(const mjModel* m, const mjData* d, const PandaRobot& robot, int object_body, double max_angle_deg);

}  // namespace ig::sim
