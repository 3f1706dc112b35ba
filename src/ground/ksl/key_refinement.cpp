#include "ground/ksl/key_refinement.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ig::ground {

int64_t refinement_half_width(int64_t L, int64_t T) {
  if (T < 2 || L <= T) return 0;
  const double span = static_cast<double>(L - 1) / static_cast<double>(T - 1);
  return static_cast<int64_t>(std::ceil(span / 2.0 - 1e-9));
}

std::vector<std::vector<int64_t>> refine_keys_in_cell(const std::vector<Array<float>>& fc,
                                                      const std::vector<std::vector<int64_t>>& index, int64_t T) {
  if (fc.size() != index.size()) fail("refinement", "f^c and keys cover different trajectory counts");
  std::vector<std::vector<int64_t>> out = index;
  for (size_t i = 0; i < fc.size(); ++i) {
    const int64_t K = fc[i].dim(0), L = fc[i].dim(1);
    if (static_cast<int64_t>(index[i].size()) != K) fail("refinement", "f^c and keys cover different concept counts");
    const int64_t w = refinement_half_width(L, T);
    for (int64_t k = 0; k < K; ++k) {
      const int64_t key = std::clamp<int64_t>(index[i][k], 0, L - 1);
      int64_t lo = std::max<int64_t>(0, key - w), hi = std::min<int64_t>(L - 1, key + w);
      // Keys in order stay in order: not below the previous concept's
      // refined key, not above the next one's unrefined key (moving each
      // key alone put 10-34 % of the trajectories out of order at medium
      // noise, docs/ksl-net.md); a window always keeps the key itself.
      if (k > 0) lo = std::max(lo, std::min(out[i][k - 1], key));
      if (k + 1 < K) hi = std::min(hi, std::max(std::clamp<int64_t>(index[i][k + 1], 0, L - 1), key));
      int64_t best = key;
      for (int64_t t = lo; t <= hi; ++t)
        if (fc[i].at(k, t) > fc[i].at(k, best)) best = t;
      out[i][k] = best;
    }
  }
  return out;
}

}  // namespace ig::ground
