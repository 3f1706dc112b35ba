#pragma once
// PegInsertionSide geometry (ManiSkill2 v0): a box peg [L, r, r] with a
// distinguishable head half (+x) and a static box whose horizontal square hole
// is a real cavity, built from four wall boxes around it. No MuJoCo types
// here: the task scene (peg_insertion.cpp) turns these into MJCF.
//
// Frames. Peg frame: origin at the peg centre, x along the peg, head at
// x = +L. Box frame: origin at the box centre, the hole runs along x through
// the whole depth [-L, L] (entrance at x = -L faces the peg), the hole axis is
// offset by `center` (y, z). Hole frame = box frame translated by (0, cy, cz):
// success needs the peg head at x >= -0.015 in it ("half inserted").
#include <array>
#include <string>
#include <vector>

namespace ig::sim {

struct PegSize {
  double half_length = 0.1;  // L (m); the box is 2L deep and 2L high
  double radius = 0.02;      // r: the peg's half-width and half-height (m)
  double clearance = 0.003;  // hole radius - peg radius (m)
  double hole_radius() const { return radius + clearance; }
};

// Physical bounds the scene and the gripper allow (docs/tasks-peg-faucet.md).
struct PegBounds {
  static constexpr double min_half_length = 0.03, max_half_length = 0.2;
  static constexpr double min_radius = 0.008, max_radius = 0.035;  // 2r <= the 0.08 m finger opening
  static constexpr double min_clearance = 0.0005, max_clearance = 0.02;
};

// Throws ig::Error "SOURCE: FIELD: what" for a size that cannot be built or
// grasped: radius >= half-length, walls thinner than the hole offset allows,
// values outside PegBounds, NaN.
void validate_peg_size(const PegSize& size, const std::string& source = "reset_kwargs");

// ManiSkill2's training ranges: L ~ U(0.075, 0.125), r ~ U(0.015, 0.025).
struct PegTrainingRange {
  static constexpr double half_length_lo = 0.075, half_length_hi = 0.125;
  static constexpr double radius_lo = 0.015, radius_hi = 0.025;
};

struct BoxPart {
  std::array<double, 3> half_size;
  std::array<double, 3> pos;  // in the box frame
};

// The four walls of a box with a square hole of half-width `inner` through
// x, outer half-size `outer` in y and z, half-depth `depth`, the hole axis at
// (center[0], center[1]) in y-z. Walls +y, -y (full height) then +z, -z.
std::vector<BoxPart> box_with_hole_parts(double inner, double outer, double depth,
                                         std::array<double, 2> center);

// Largest |center| component the randomisation uses: 0.5 (L - r).
double max_hole_offset(const PegSize& size);

}  // namespace ig::sim

namespace ig::sim {

// MJCF <body> fragments (for <worldbody>). The peg: free body "peg" with one
// collision box "peg" (render group 3) and two visual halves, "peg_head"
// (red, +x) and "peg_tail" (blue), and a site "peg_head" at x = +L. Density
// 1000 as ManiSkill2. pos/quat (wxyz) give the initial pose.
std::string peg_body_mjcf(const PegSize& size, std::array<double, 3> pos, std::array<double, 4> quat);
// The static box "box_with_hole" (walls "box_wall0..3") with a site
// "box_hole" at the hole frame, placed at pos/quat.
std::string box_with_hole_mjcf(const PegSize& size, std::array<double, 2> center, std::array<double, 3> pos,
                               std::array<double, 4> quat);

}  // namespace ig::sim
