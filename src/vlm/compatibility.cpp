#include "vlm/compatibility.h"

#include <algorithm>
#include <cmath>

namespace ig {

std::vector<float> enhanced_compatibility(const float* f, int64_t M, int64_t stride, int64_t T, double tau) {
  std::vector<double> acc(static_cast<size_t>(T), 0.0), e(static_cast<size_t>(T));
  for (int64_t m = 0; m < M; ++m) {
    const float* row = f + m * stride;
    double mx = -INFINITY;
    for (int64_t t = 0; t < T; ++t) mx = std::max(mx, tau * row[t]);
    double sum = 0;
    for (int64_t t = 0; t < T; ++t) sum += (e[t] = std::exp(tau * row[t] - mx));
    for (int64_t t = 0; t < T; ++t) acc[t] += e[t] / sum;
  }
  std::vector<float> out(static_cast<size_t>(T));
  for (int64_t t = 0; t < T; ++t) out[t] = static_cast<float>(acc[t] / static_cast<double>(M));
  return out;
}

Array<float> enhanced_compatibility(const Scores& s, double tau) {
  const int64_t N = s.N(), K = s.K(), M = s.M(), Tmax = s.Tmax();
  Array<float> out({N, K, Tmax}, 0.0f);
  for (int64_t i = 0; i < N; ++i)
    for (int64_t k = 0; k < K; ++k) {
      const auto fc = enhanced_compatibility(s.series(i, k, 0), M, Tmax, s.lengths[i], tau);
      std::copy(fc.begin(), fc.end(), out.data.begin() + (i * K + k) * Tmax);
    }
  return out;
}

}  // namespace ig
