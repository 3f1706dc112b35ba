#pragma once
// The soft index of KSL-Net (paper Eq. 6, method.md §2): t̂ = Σ_t t·p[t],
// and reading a time series at a continuous time by linear interpolation,
// so that losses evaluated "at t̂" pass gradients back to p.
#include <torch/torch.h>

namespace ig::ground {

// p [..., T] (rows on the simplex) -> t̂ [...], in frames 0..T-1.
torch::Tensor soft_index(const torch::Tensor& p);

// values [B, T, D], t [B, K] continuous times -> [B, K, D]: values at t,
// linearly interpolated between the two neighbouring frames. t is clamped
// to [0, T-1] first (so t̂ - Δt before the start reads frame 0). The
// gradient w.r.t. t is the local slope (zero where clamped).
torch::Tensor interpolate_at(const torch::Tensor& values, const torch::Tensor& t);

// series [B, K, T] (one series per trajectory and concept), t [B, K] ->
// [B, K]: series[b, k] read at t[b, k] by linear interpolation (clamped).
torch::Tensor interpolate_series_at(const torch::Tensor& series, const torch::Tensor& t);

}  // namespace ig::ground
