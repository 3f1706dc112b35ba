#include "ground/losses/loss_infoboost.h"

#include "core/error.h"
#include "ground/ksl/soft_index.h"

namespace ig::ground {

InfoEstimator parse_info_estimator(const std::string& name) {
  if (name == "marginal") return InfoEstimator::Marginal;
  if (name == "difference") return InfoEstimator::Difference;
  if (name == "consensus") return InfoEstimator::Consensus;
  fail("--info-estimator", "must be marginal, difference or consensus, got '" + name + "'");
}

std::string info_estimator_name(InfoEstimator e) {
  switch (e) {
    case InfoEstimator::Marginal: return "marginal";
    case InfoEstimator::Difference: return "difference";
    case InfoEstimator::Consensus: return "consensus";
  }
  return "?";
}

torch::Tensor batch_state_variance(const torch::Tensor& states, const torch::Tensor& t) {
  auto s = interpolate_at(states, t);  // [B, K, S]
  // Population variance over the batch (dim 0); a batch of one has none.
  auto var = s.var(/*dim=*/0, /*unbiased=*/false);  // [K, S]
  return var.mean(/*dim=*/1).sum();
}

torch::Tensor batch_step_variance(const torch::Tensor& states, const torch::Tensor& t, const torch::Tensor& t_ref) {
  auto s = interpolate_at(states, t) - interpolate_at(states, t_ref);  // [B, K, S]
  return s.var(/*dim=*/0, /*unbiased=*/false).mean(/*dim=*/1).sum();
}

torch::Tensor loss_infoboost(const torch::Tensor& states, const torch::Tensor& t_hat, double dt, double dt2,
                             InfoEstimator estimator) {
  TORCH_CHECK(states.dim() == 3 && t_hat.dim() == 2 && states.size(0) == t_hat.size(0),
              "loss_infoboost: states [B,T,S] and t_hat [B,K] expected");
  TORCH_CHECK(dt < dt2, "loss_infoboost: dt must be smaller than dt2");
  if (estimator == InfoEstimator::Consensus) {
    // The value at t̂; the gradient of each concept's common shift removed.
    const auto mean = t_hat.mean(/*dim=*/0, /*keepdim=*/true);
    return batch_state_variance(states, t_hat - mean + mean.detach());
  }
  if (estimator == InfoEstimator::Difference)
    return batch_step_variance(states, t_hat - dt, t_hat) - batch_step_variance(states, t_hat - dt2, t_hat);
  return batch_state_variance(states, t_hat - dt) - batch_state_variance(states, t_hat - dt2);
}

}  // namespace ig::ground
