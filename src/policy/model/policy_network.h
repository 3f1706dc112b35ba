#pragma once
// One trainable policy of any architecture (cotpc, dt, bc) behind the two
// things training and rollouts need: the training loss of a batch and the
// next action of a batch of environments. Everything that differs between
// architectures is here; the trainer and the rollouts do not branch on it.
//
// Loss (reference, policy.md): per-step action MSE (mean over the action
// dims) times the window's length mask, averaged over B x L, L the batch's
// longest window (padding counts in the denominator; the reference's
// get_loss -- policy.md's "B x 60" is the case of windows of full length); CoTPC adds key_loss_weight x MSE of the
// predicted key states over B x K x S. BC: action MSE over B x A.
// PolicyConfig::causal_action_loss (cotpc, not the reference): the action
// MSE only at steps t >= r / 2, r the window's key-state cut-off, each
// window's kept steps weighted by its valid steps / its kept steps.
#include <torch/torch.h>

#include "policy/model/bc_model.h"
#include "policy/model/cotpc_model.h"
#include "policy/policy_config.h"
#include "policy/training/window_sampler.h"

namespace ig::policy {

struct PolicyLosses {
  torch::Tensor total, action, key;  // key undefined without key states
};

class PolicyNetwork {
 public:
  explicit PolicyNetwork(const PolicyConfig& c);

  const PolicyConfig& config() const { return cfg_; }
  torch::nn::Module& module();
  int64_t parameter_count() const;
  // Without the global position table (the reference's printed count
  // depends on the data's max_T through it); equal to parameter_count() for bc.
  int64_t parameter_count_without_global_table() const;

  WindowBatch sample(WindowSampler& sampler) const;
  // `batch_total` (default: b's own size) is the batch size the loss
  // averages over, so that a batch's chunks (policy/training/data_parallel.h)
  // sum to the loss of the whole batch.
  PolicyLosses loss(const WindowBatch& b, int64_t batch_total = -1);

  // Next actions of E environments from their histories: states [E, L, S]
  // (the last L <= context states, newest last), actions [E, L-1, A] (the
  // actions taken between them; may be undefined when L == 1), timesteps
  // [E] int64 (the history's start time). BC reads the newest state only.
  torch::Tensor act(const torch::Tensor& states, const torch::Tensor& actions, const torch::Tensor& timesteps);

  Cotpc& transformer() { return cotpc_; }  // cotpc, dt

 private:
  PolicyConfig cfg_;
  Cotpc cotpc_{nullptr};
  Bc bc_{nullptr};
};

}  // namespace ig::policy
