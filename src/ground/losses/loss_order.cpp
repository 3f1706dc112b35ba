#include "ground/losses/loss_order.h"

namespace ig::ground {

torch::Tensor loss_order(const torch::Tensor& t_hat, double margin) {
  TORCH_CHECK(t_hat.dim() == 2, "loss_order: t_hat [B,K] expected");
  const int64_t K = t_hat.size(1);
  const double B = static_cast<double>(t_hat.size(0));
  if (K < 2) return t_hat.sum() * 0.0;
  auto gap = t_hat.narrow(1, 0, K - 1) - t_hat.narrow(1, 1, K - 1) + margin;
  return torch::relu(gap).sum() / B;
}

}  // namespace ig::ground
