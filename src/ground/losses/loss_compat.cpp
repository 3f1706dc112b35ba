#include "ground/losses/loss_compat.h"

#include "ground/ksl/soft_index.h"

namespace ig::ground {

torch::Tensor loss_compat(const torch::Tensor& fc, const torch::Tensor& t_hat) {
  TORCH_CHECK(fc.dim() == 3 && t_hat.dim() == 2, "loss_compat: fc [B,K,T], t_hat [B,K] expected");
  const double B = static_cast<double>(fc.size(0));
  return -interpolate_series_at(fc, t_hat).sum() / B;
}

}  // namespace ig::ground
