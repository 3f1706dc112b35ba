#pragma once
// Compatibility loss (paper Eq. 6): comp = -Σ_{i,k} f^c(i, k, t̂_k^i), f^c
// read at the continuous soft index by linear interpolation.
//
// Normalisation (docs/ksl-net.md): the sum is divided by the batch size B
// (per trajectory, so λ's do not depend on B), and f^c is expected in
// "relative to uniform" units (each row rescaled to mean 1 over time, done
// by trajectory_features), so the term does not shrink as T grows.
#include <torch/torch.h>

namespace ig::ground {

// fc [B, K, T], t_hat [B, K] -> scalar.
torch::Tensor loss_compat(const torch::Tensor& fc, const torch::Tensor& t_hat);

}  // namespace ig::ground
