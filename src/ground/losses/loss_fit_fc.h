#pragma once
// Warm-start loss (beyond the paper; docs/ksl-net.md, "Variants"): the
// cross-entropy of KSL-Net's p against f^c normalised over time,
//   fit = (1/B) Σ_{i,k} −Σ_t q_k^i[t] log p_k^i[t],   q = f^c / Σ_t f^c.
// Unlike the compatibility term, which reads f^c at the soft index only and
// has no gradient where f^c is flat, this one pulls p's mass towards f^c's
// wherever t̂ starts: the cure for keys stuck far from their peak (on
// PegInsertionSide's "tip aligned" concept most keys were). Used alone for
// the first epochs (`--warm-start`), then the paper's losses take over.
#include <torch/torch.h>

namespace ig::ground {

// log_p [B, K, T] (log-softmax of the logits), fc [B, K, T] >= 0 -> scalar.
// A row of f^c that sums to 0 (e.g. all padding) contributes 0.
torch::Tensor loss_fit_fc(const torch::Tensor& log_p, const torch::Tensor& fc);

}  // namespace ig::ground
