#include "sim/recording/maniskill3_peg_draw.h"

#include "sim/recording/numpy_random_state.h"

namespace ig::sim {

ManiSkill3PegDraw maniskill3_peg_draw(uint32_t episode_seed) {
  NumpyRandomState rng(episode_seed);
  using R = ManiSkill3PegRange;
  ManiSkill3PegDraw d;
  d.size.half_length = rng.uniform(R::half_length_lo, R::half_length_hi);
  d.size.radius = rng.uniform(R::radius_lo, R::radius_hi);
  d.size.clearance = R::clearance;
  const double u = rng.uniform(-1, 1), v = rng.uniform(-1, 1);
  d.center = {max_hole_offset(d.size) * u, max_hole_offset(d.size) * v};
  return d;
}

}  // namespace ig::sim
