#include "ground/losses/loss_entropy.h"

#include <cmath>

namespace ig::ground {

torch::Tensor loss_entropy(const torch::Tensor& log_p) {
  TORCH_CHECK(log_p.dim() == 3, "loss_entropy: log_p [B,K,T] expected");
  const int64_t T = log_p.size(2);
  const double B = static_cast<double>(log_p.size(0));
  if (T < 2) return log_p.sum() * 0.0;  // one frame: no uncertainty
  // Clamping keeps p = 0 (log p = -inf) at 0 * finite = 0 instead of NaN.
  auto h = -(log_p.exp() * log_p.clamp_min(-1e4)).sum(-1);  // [B, K] nats
  return h.sum() / (B * std::log(static_cast<double>(T)));
}

}  // namespace ig::ground
