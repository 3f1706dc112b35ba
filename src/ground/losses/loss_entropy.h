#pragma once
// Entropy loss (paper Eq. 8): ent = Σ_{i,k} H(p_k^i), pushing every key-state
// distribution towards an indicator. Normalised per trajectory (divided by
// the batch size B) and by log T, so each (i, k) contributes a value in
// [0, 1] whatever the batch size and normalised length.
#include <torch/torch.h>

namespace ig::ground {

// log_p [B, K, T] (log-softmax of KSL-Net's logits) -> scalar.
torch::Tensor loss_entropy(const torch::Tensor& log_p);

}  // namespace ig::ground
