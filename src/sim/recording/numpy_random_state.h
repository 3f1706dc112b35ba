#pragma once
// The draws of numpy's legacy np.random.RandomState(seed), bit for bit, for
// reproducing what another simulator drew from a recorded episode seed
// (ManiSkill3 seeds its per-episode randomisation with RandomState(seed) and
// records only the seed). numpy seeds MT19937 with init_genrand(seed), the
// same seeding std::mt19937's constructor uses, and makes a double from two
// 32-bit outputs as (a >> 5, b >> 6) / 2^53 (numpy's legacy random_sample).
// Only what we need: random_sample and uniform, in numpy's call order.
#include <cstdint>
#include <random>

namespace ig::sim {

class NumpyRandomState {
 public:
  explicit NumpyRandomState(uint32_t seed) : mt_(seed) {}
  // np.random.RandomState.random_sample(): [0, 1) with 53 random bits.
  double random_sample();
  // np.random.RandomState.uniform(lo, hi): lo + (hi - lo) * random_sample().
  // uniform(lo, hi, size=(n,)) is n of these in a row.
  double uniform(double lo, double hi) { return lo + (hi - lo) * random_sample(); }

 private:
  std::mt19937 mt_;
};

}  // namespace ig::sim
