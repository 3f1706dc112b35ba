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
//
// Estimators of the entropies (InfoEstimator):
//   Marginal    the paper's Eq. 7 above: Var_i s(t̂ − Δt), a marginal
//               variance, dominated by absolute positions (cube, goal).
//   Difference  a conditional form of Eq. 5, H(s_{t−Δt} | s_t) under a
//               Gaussian random-walk model: Var_i [s(t̂ − Δt) − s(t̂)], the
//               spread of the path that led to the key state rather than of
//               where it happened.
//   Consensus   not a boost: Σ_k mean_d Var_i s(t̂_k^i), the spread of the
//               states at the keys themselves, with the batch's common shift
//               of each concept's keys taken out of the gradient (t̂ − mean_i
//               t̂ + stop-gradient(mean_i t̂)), so it can only align the
//               trajectories' keys with one another, never move them all
//               (Δt and Δt' are unused). Why: read per trajectory, Eq. 7's
//               −Var s(t̂ − Δt') term rewards keys that disagree, and on our
//               demos the boost's minimum is 2-8 frames off the keys
//               (docs/ksl-net.md, "Why the boost does not point at our keys").
#include <torch/torch.h>

#include <string>

namespace ig::ground {

enum class InfoEstimator { Marginal, Difference, Consensus };

// "marginal" | "difference" | "consensus"; anything else -> ig::Error naming --info-estimator.
InfoEstimator parse_info_estimator(const std::string& name);
std::string info_estimator_name(InfoEstimator e);

// states [B, T, S], t_hat [B, K] -> scalar. dt < dt2, both in frames at the
// normalised length.
torch::Tensor loss_infoboost(const torch::Tensor& states, const torch::Tensor& t_hat, double dt, double dt2,
                             InfoEstimator estimator = InfoEstimator::Marginal);

// Σ_k mean_d Var_i(states at t) for given times t [B, K] (the building block).
torch::Tensor batch_state_variance(const torch::Tensor& states, const torch::Tensor& t);
// Σ_k mean_d Var_i(states at t − states at t_ref) (the Difference estimator's block).
torch::Tensor batch_step_variance(const torch::Tensor& states, const torch::Tensor& t, const torch::Tensor& t_ref);

}  // namespace ig::ground
