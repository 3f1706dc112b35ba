#pragma once
// The Franka Panda arm with its parallel-jaw hand, built in code as MJCF
// (primitive geoms only, no mesh files). Task-independent: every task scene
// embeds panda_body_xml() and panda_actuator_xml() (sim/world/scene_mjcf.h).
//
// Kinematic chain, limits and torques follow method.md §7; link masses and
// inertias are those published for the real arm (Franka's URDF values).
#include <array>
#include <string>

namespace ig::sim::panda {

constexpr int kArmDof = 7;
constexpr int kFingerDof = 2;
constexpr int kDof = kArmDof + kFingerDof;  // qpos/qvel layout of the agent

// Base position in the world (ManiSkill2 tabletop scenes).
constexpr std::array<double, 3> kBasePos = {-0.615, 0.0, 0.0};

constexpr std::array<double, kArmDof> kLower = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
constexpr std::array<double, kArmDof> kUpper = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
constexpr std::array<double, kArmDof> kTorque = {87, 87, 87, 87, 12, 12, 12};
constexpr double kFingerMax = 0.04;  // each finger slides 0..0.04 m

// Distance of the tool centre point (between the fingertip pads) from the
// hand frame along its z axis (Franka's TCP offset).
constexpr double kTcpOffset = 0.1034;

// PD gains of the pd_joint_delta_pos arm servo, per joint: critically
// damped with a natural frequency of ~150 rad/s for the joint's inertia at
// the rest pose (diag of the mass matrix incl. armature: 2.0, 2.4, 1.5, 1.1,
// 0.077, 0.105, 0.057 kg m^2), so a commanded delta settles within one 50 ms
// control step (residual (1 + 7.5) e^-7.5 < 1%) wherever the torque limits
// allow; large
// deltas of the heavy joints are torque-limited (docs/sim.md reports the
// tracking error).
constexpr std::array<double, kArmDof> kArmKp = {45000, 53600, 33800, 24400, 1740, 2360, 1280};
constexpr std::array<double, kArmDof> kArmKd = {600, 714, 451, 325, 23.2, 31.5, 17.1};
// The finger servo: ManiSkill2's gripper drive (stiffness 1e3, damping 1e2,
// force limit 100 N).
constexpr double kFingerKp = 1000, kFingerKd = 100, kFingerForce = 100;  // ManiSkill2's gripper drive

// Names used in the MJCF (joints panda_joint1..7, panda_finger_joint1/2).
std::string joint_name(int i);  // 0..8
inline const char* kTcpSite = "tcp";
inline const char* kHandBody = "panda_hand";
inline const char* kLeftFinger = "panda_leftfinger";
inline const char* kRightFinger = "panda_rightfinger";

// <body name="panda_link0" ...> ... </body> for the worldbody.
std::string body_xml();
// Actuators: 7 arm position servos (force-limited), 2 finger servos.
std::string actuator_xml();

}  // namespace ig::sim::panda
