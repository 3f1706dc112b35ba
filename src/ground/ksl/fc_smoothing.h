#pragma once
// Annealed smoothing of f^c over time: the default cure for stuck concepts
// (docs/ksl-net.md, "Stuck concepts").
//
// The compatibility term reads f^c at t̂ only, so its gradient is f^c's local
// slope; a sharp f^c (τ = 100 on a peak 5-8 hundredths of cosine above the
// background) is flat a few frames from its peak, and a concept whose t̂
// starts far away never moves. Training therefore starts on f^c convolved
// with a Gaussian of width σ_0 (a share of the trajectory length), which
// reaches across the whole trajectory, and narrows it linearly to 0 (the
// unsmoothed f^c) over the first share of the epochs: coarse to fine.
#include <torch/torch.h>

#include <cstdint>

namespace ig::ground {

// fc [N, K, T] and valid [N, T] (1 inside trajectory i, 0 in its zero
// padding) -> fc smoothed along time by a Gaussian of standard deviation
// `sigma` frames, as a normalised convolution (Σ_j w(t-j) f(j) / Σ_j w(t-j)
// over valid j, so the ends are not pulled towards 0), 0 in the padding,
// each row rescaled to mean 1 over its valid frames (f^c stays "relative to
// uniform"). sigma <= 0 returns fc unchanged.
torch::Tensor smooth_over_time(const torch::Tensor& fc, const torch::Tensor& valid, double sigma);

// σ in epoch e (0-based): sigma0 · (1 − e / anneal_epochs), 0 from
// anneal_epochs on.
double annealed_sigma(double sigma0, int64_t epoch, int64_t anneal_epochs);

}  // namespace ig::ground
