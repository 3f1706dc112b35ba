#include "ground/ksl/soft_index.h"

namespace ig::ground {

torch::Tensor soft_index(const torch::Tensor& p) {
  const int64_t T = p.size(-1);
  auto t = torch::arange(T, p.options());
  return (p * t).sum(-1);
}

// Shared core: x [B, R, T] rows, t [B, R] -> [B, R].
static torch::Tensor lerp_rows(const torch::Tensor& x, const torch::Tensor& t) {
  const int64_t T = x.size(-1);
  auto tc = t.clamp(0.0, static_cast<double>(T - 1));
  // floor is piecewise constant: the gradient flows through the weight w.
  auto lo = tc.detach().floor().clamp(0, std::max<int64_t>(T - 2, 0)).to(torch::kLong);
  auto hi = (lo + 1).clamp_max(T - 1);
  auto w = tc - lo.to(tc.dtype());
  auto a = x.gather(-1, lo.unsqueeze(-1)).squeeze(-1);
  auto b = x.gather(-1, hi.unsqueeze(-1)).squeeze(-1);
  return a + w * (b - a);
}

torch::Tensor interpolate_series_at(const torch::Tensor& series, const torch::Tensor& t) {
  TORCH_CHECK(series.dim() == 3 && t.dim() == 2 && series.size(0) == t.size(0) && series.size(1) == t.size(1),
              "interpolate_series_at: series [B,K,T] and t [B,K] expected");
  return lerp_rows(series, t);
}

torch::Tensor interpolate_at(const torch::Tensor& values, const torch::Tensor& t) {
  TORCH_CHECK(values.dim() == 3 && t.dim() == 2 && values.size(0) == t.size(0),
              "interpolate_at: values [B,T,D] and t [B,K] expected");
  const int64_t B = values.size(0), T = values.size(1), D = values.size(2), K = t.size(1);
  // [B, T, D] -> [B, D, T] rows; read all D rows at each of the K times.
  auto rows = values.transpose(1, 2).unsqueeze(1).expand({B, K, D, T});  // [B,K,D,T]
  auto tt = t.unsqueeze(-1).expand({B, K, D});
  return lerp_rows(rows, tt);  // [B, K, D]
}

}  // namespace ig::ground
