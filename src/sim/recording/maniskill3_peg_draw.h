#pragma once
// The peg and hole that ManiSkill3's PegInsertionSide-v1 builds for an
// episode, which its recordings do not store: _load_scene draws, from the
// episode's np.random.RandomState(episode_seed) and in this order,
//   lengths = uniform(0.085, 0.125)            (peg half-length = box half-size)
//   radii   = uniform(0.015, 0.025)            (peg half-width; hole + 3 mm)
//   centers = 0.5 (L - r) * uniform(-1, 1, size=(2,))   (hole axis offset y, z)
// (mani_skill/envs/tasks/tabletop/peg_insertion_side.py at ManiSkill3 commit
// b67eba7, with one environment, which reconfigures, and so redraws, at
// every reset). The recorded initial poses check the draw: the peg lies on
// the table (z = r) and the box stands on it (z = L) at row 0.
#include <array>
#include <cstdint>

#include "sim/tasks/peg_geometry.h"

namespace ig::sim {

struct ManiSkill3PegDraw {
  PegSize size;                 // half_length, radius, clearance 0.003
  std::array<double, 2> center;  // hole axis offset in the box frame (y, z)
};

ManiSkill3PegDraw maniskill3_peg_draw(uint32_t episode_seed);

// ManiSkill3 v1's half-length range (ManiSkill2 v0 drew from 0.075).
struct ManiSkill3PegRange {
  static constexpr double half_length_lo = 0.085, half_length_hi = 0.125;
  static constexpr double radius_lo = 0.015, radius_hi = 0.025;
  static constexpr double clearance = 0.003;
};

}  // namespace ig::sim
