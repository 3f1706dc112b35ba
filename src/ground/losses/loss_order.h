#pragma once
// Order (chronology) loss (paper Eq. 8):
//   order = Σ_{i,k} max(t̂_k^i - t̂_{k+1}^i + n, 0),
// a hinge that wants each concept at least n frames (n < 5) before the next.
// In frames at the normalised length, divided by the batch size B.
#include <torch/torch.h>

namespace ig::ground {

// t_hat [B, K] -> scalar (0 when K == 1).
torch::Tensor loss_order(const torch::Tensor& t_hat, double margin);

}  // namespace ig::ground
