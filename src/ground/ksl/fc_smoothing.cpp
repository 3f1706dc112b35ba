#include "ground/ksl/fc_smoothing.h"

namespace ig::ground {

torch::Tensor smooth_over_time(const torch::Tensor& fc, const torch::Tensor& valid, double sigma) {
  TORCH_CHECK(fc.dim() == 3 && valid.dim() == 2 && valid.size(0) == fc.size(0) && valid.size(1) == fc.size(2),
              "smooth_over_time: fc [N,K,T] and valid [N,T] expected");
  if (!(sigma > 0)) return fc;
  const int64_t T = fc.size(2);
  auto t = torch::arange(T, fc.options());
  auto d = t.unsqueeze(0) - t.unsqueeze(1);               // [T, T]: j - t
  auto w = torch::exp(-0.5 * (d / sigma).pow(2));         // w[t][j]
  auto v = valid.to(fc.dtype()).unsqueeze(1);             // [N, 1, T]
  auto num = torch::matmul(fc * v, w.t());                // [N, K, T]: Σ_j f(j) w(t, j)
  auto den = torch::matmul(v, w.t()).clamp_min(1e-12);    // [N, 1, T]
  auto s = num / den * v;
  auto mean = s.sum(-1, true) / v.sum(-1, true).clamp_min(1.0);
  return s / mean.clamp_min(1e-12);
}

double annealed_sigma(double sigma0, int64_t epoch, int64_t anneal_epochs) {
  if (epoch >= anneal_epochs || anneal_epochs <= 0) return 0.0;
  return sigma0 * (1.0 - static_cast<double>(epoch) / static_cast<double>(anneal_epochs));
}

}  // namespace ig::ground
