#include "data/obs_stats.h"

#include <cmath>

#include "core/error.h"

namespace ig {

ObsStats obs_stats(const std::vector<Episode>& episodes) {
  if (episodes.empty()) fail("obs_stats", "episodes", "no episodes");
  const int64_t D = episodes.front().obs.dim(1);
  std::vector<double> s(D, 0.0), s2(D, 0.0);
  double n = 0;
  for (const auto& ep : episodes)
    for (int64_t t = 0; t < ep.obs.dim(0); ++t, n += 1)
      for (int64_t d = 0; d < D; ++d) {
        const double v = ep.obs.at(t, d);
        s[d] += v;
        s2[d] += v * v;
      }
  ObsStats st{std::vector<double>(D, 0.0), std::vector<double>(D, 0.0)};
  for (int64_t d = 0; d < D; ++d) {
    st.mean[d] = s[d] / n;
    const double var = s2[d] / n - st.mean[d] * st.mean[d];
    st.inv_std[d] = var > 1e-12 ? 1.0 / std::sqrt(var) : 0.0;
  }
  return st;
}

}  // namespace ig
