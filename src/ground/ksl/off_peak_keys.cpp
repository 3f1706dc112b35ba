#include "ground/ksl/off_peak_keys.h"

#include <algorithm>

namespace ig::ground {

std::vector<double> off_peak_share(const torch::Tensor& fc, const std::vector<std::vector<int64_t>>& index,
                                   double fraction) {
  TORCH_CHECK(fc.dim() == 3 && fc.size(0) == static_cast<int64_t>(index.size()),
              "off_peak_share: fc [N,K,T] with one index row per trajectory expected");
  const int64_t N = fc.size(0), K = fc.size(1), T = fc.size(2);
  const auto f = fc.contiguous().to(torch::kFloat);
  const float* p = f.data_ptr<float>();
  std::vector<double> share(K, 0.0);
  for (int64_t i = 0; i < N; ++i)
    for (int64_t k = 0; k < K; ++k) {
      const float* row = p + (i * K + k) * T;
      const float peak = *std::max_element(row, row + T);
      const int64_t t = std::clamp<int64_t>(index[i][k], 0, T - 1);
      if (row[t] < fraction * peak) share[k] += 1.0;
    }
  for (auto& s : share) s /= std::max<int64_t>(N, 1);
  return share;
}

}  // namespace ig::ground
