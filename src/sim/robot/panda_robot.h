#pragma once
// Indices of the Panda's joints, actuators, bodies and geoms inside a
// compiled scene, and the robot-level physics every task shares: start
// pose, gravity compensation, agent observation, TCP pose.
#include <array>
#include <random>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/robot/panda_mjcf.h"

namespace ig::sim {

struct PandaRobot {
  explicit PandaRobot(const mjModel* m);

  std::array<int, panda::kDof> qpos_adr{}, dof_adr{}, actuator{};
  int tcp_site = -1, hand_body = -1, base_body = -1;
  std::array<int, 2> finger_body{};               // left, right
  std::array<std::vector<int>, 2> finger_geoms;  // every geom on each finger

  // ManiSkill2's rest pose [0, pi/8, 0, -5pi/8, 0, 3pi/4, pi/4] plus
  // N(0, noise) on the arm joints, fingers open (0.04); zero velocity.
  void set_start_pose(const mjModel* m, mjData* d, std::mt19937_64& rng, double noise = 0.02) const;

  // Cancels gravity and Coriolis forces on the arm joints (MuJoCo 2.2.2
  // has no gravcomp): qfrc_applied = qfrc_bias for the 7 arm dofs. Call
  // after mj_step1 / mj_fwdVelocity, before the acceleration stage.
  void compensate_gravity(const mjModel* m, mjData* d) const;

  // qpos 9, qvel 9, base_pose 7 (xyz + quat wxyz), appended to `out`.
  void append_agent_obs(const mjModel* m, const mjData* d, std::vector<float>& out) const;
  // TCP pose: position of the tcp site and the hand's orientation (wxyz).
  std::array<double, 7> tcp_pose(const mjData* d) const;

  // max |qvel| over the arm joints <= thresh (ManiSkill2 check_robot_static).
  bool is_static(const mjData* d, double thresh = 0.2) const;
};

}  // namespace ig::sim
