#pragma once
// Information-boost loss (paper Eq. 7, method.md §2):
//   infoboost = Σ_k [ Var_i(s^i at t̂_k^i - Δt) - Var_i(s^i at t̂_k^i - Δt') ]
// with Δt < Δt'. Var_i is the population variance across the batch's
// trajectories, taken per state dimension and then averaged over the S
// dimensions (the paper sums; averaging only rescales λ_i and keeps it
// independent of the state dimension). States are standardised per
// dimension beforehand (trajectory_features), so each term lies roughly in
// [0, 1] per concept. States at continuous times are linearly
// interpolated (clamped to [0, T-1]) so gradients reach t̂ and p.
//
// Minimising it makes the states just before each key state agree across
// demonstrations (low conditional entropy) while states further back stay
// diverse: the key state is where the information boost is maximal.
#include <torch/torch.h>

namespace ig::ground {

// states [B, T, S], t_hat [B, K] -> scalar. dt < dt2, both in frames at the
// normalised length.
torch::Tensor loss_infoboost(const torch::Tensor& states, const torch::Tensor& t_hat, double dt, double dt2);

// Σ_k mean_d Var_i(states at t) for given times t [B, K] (the building block).
torch::Tensor batch_state_variance(const torch::Tensor& states, const torch::Tensor& t);

}  // namespace ig::ground
