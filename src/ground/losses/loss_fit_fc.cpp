#include "ground/losses/loss_fit_fc.h"

namespace ig::ground {

torch::Tensor loss_fit_fc(const torch::Tensor& log_p, const torch::Tensor& fc) {
  TORCH_CHECK(log_p.dim() == 3 && log_p.sizes() == fc.sizes(), "loss_fit_fc: log_p and fc [B,K,T] expected");
  const auto q = fc / fc.sum(-1, /*keepdim=*/true).clamp_min(1e-12);
  // Clamping keeps a padded step (p = 0, log p very negative, q = 0) at 0.
  return -(q * log_p.clamp_min(-1e4)).sum() / static_cast<double>(log_p.size(0));
}

}  // namespace ig::ground
