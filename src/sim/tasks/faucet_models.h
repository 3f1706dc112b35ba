#pragma once
// Procedurally generated faucets for TurnFaucet: a fixed base and one handle
// on a revolute joint with limits. Families: lever, knob (with a pointer
// fin), cross, wheel for training; zero-shot models add families never seen
// in training (star, tbar, paddle) and clearly new proportions (a large
// wheel on a horizontal axis). Every model has a stable id; the list is
// fixed (adding a model appends, never reorders).
//
// Frames. Faucet frame: origin on the table under the base, z up, -x faces
// the robot. Handle frame H (the handle body): origin on the joint axis,
// z = joint axis; at joint angle q the handle's reference arm (local +x)
// points at azimuth start_azimuth + (q - q_min) about the axis, measured
// from the reference direction (see handle_reference_dir in the .cpp).
#include <array>
#include <string>
#include <vector>

namespace ig::sim {

struct FaucetModel {
  std::string id;      // stable, e.g. "lever_short"
  std::string family;  // lever, knob, cross, wheel, star, tbar, paddle
  bool zero_shot = false;

  // Base: a vertical pipe of radius base_radius and height base_height with
  // a spout (decoration that also collides).
  double base_radius = 0.03, base_height = 0.12, spout_length = 0.08;

  // Joint, in the faucet frame.
  std::array<double, 3> pivot{0, 0, 0.12};
  std::array<double, 3> axis{0, 0, 1};  // unit
  double q_min = 0, q_max = 1.6;        // rad; the episode starts at q_min
  double start_azimuth = 0;             // reference arm direction at q_min (rad)
  double damping = 0.05, frictionloss = 0.02;

  // Handle geometry (family-specific meaning, metres).
  double hub_radius = 0.015, hub_half_height = 0.015;
  double arm_length = 0.1;    // distance from the axis to the reference arm's tip / rim
  double arm_half_width = 0.008, arm_half_thickness = 0.008;
  int arms = 1;               // cross/star: number of arms; wheel: spokes
  double grip_fraction = 0.8; // grip point at grip_fraction * arm_length on the reference arm

  // Wheels carry a crank pin on the rim at spoke 0, standing out of the
  // wheel's plane along the axis, so a finger can push it from outside.
  static constexpr double kPinRadius = 0.006, kPinLength = 0.04;

  // Derived: the grip point in the handle frame, where an expert pushes (on
  // the reference arm, or on the wheel's pin).
  std::array<double, 3> grip_local() const;
  // Half-size of the handle at the grip point across the push direction
  // (the tangent of the grip point's circle).
  double push_half_width() const;
};

// All models, training first then zero-shot, in their fixed order.
const std::vector<FaucetModel>& faucet_models();
std::vector<std::string> faucet_model_ids(bool zero_shot);
// Unknown id -> ig::Error "SOURCE: model_id: unknown faucet 'x' (known: ...)".
const FaucetModel& faucet_model(const std::string& id, const std::string& source = "reset_kwargs");
// The training model a seed picks when reset_kwargs names none (documented,
// stable): training ids[seed % 10].
const std::string& faucet_model_for_seed(uint64_t seed);

// MJCF <body> fragment for <worldbody> (needs <compiler angle="radian"/>):
// body "faucet" (fixed, at pos/yaw)
// with base geoms "faucet_base*", child body "faucet_handle" with hinge
// "faucet_joint" (range [q_min, q_max], ref so that qpos = q), handle geoms
// "handle*", site "handle_grip" at the grip point.
std::string faucet_mjcf(const FaucetModel& m, std::array<double, 3> pos, double yaw);// Collision bits: the base is welded to the world, so MuJoCo's parent filter
// does not keep the hub from rubbing on it; base geoms are contype 0 /
// conaffinity 1 and handle geoms contype 2 / conaffinity 1, so base and
// handle never collide while both collide with the table, objects and the
// robot (contype 1).

}  // namespace ig::sim
