#include "policy/model/policy_network.h"

namespace ig::policy {

PolicyNetwork::PolicyNetwork(const PolicyConfig& c) : cfg_(c) {
  validate(c);
  if (c.is_transformer())
    cotpc_ = Cotpc(c);
  else
    bc_ = Bc(c);
}

torch::nn::Module& PolicyNetwork::module() {
  if (cotpc_) return *cotpc_;
  return *bc_;
}

int64_t PolicyNetwork::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : (cotpc_ ? cotpc_->parameters() : bc_->parameters())) n += p.numel();
  return n;
}

int64_t PolicyNetwork::parameter_count_without_global_table() const {
  return cotpc_ ? cotpc_->parameter_count_without_global_table() : parameter_count();
}

WindowBatch PolicyNetwork::sample(WindowSampler& sampler) const {
  return cfg_.is_transformer() ? sampler.windows(cfg_.batch) : sampler.steps(cfg_.batch);
}

PolicyLosses PolicyNetwork::loss(const WindowBatch& b, int64_t batch_total) {
  const double B = static_cast<double>(batch_total > 0 ? batch_total : b.states.size(0));
  PolicyLosses l;
  if (!cfg_.is_transformer()) {
    l.action = (bc_->forward(b.states) - b.actions).pow(2).sum() / (B * static_cast<double>(cfg_.action_dim));
    l.total = l.action;
    return l;
  }
  const auto out = cotpc_->forward(b.states, b.actions, b.timesteps, b.key_cutoff);
  const int64_t L = b.states.size(1);
  const auto step = torch::arange(L, torch::kLong).unsqueeze(0);
  auto mask = (step < b.lengths.unsqueeze(1)).to(torch::kFloat);
  if (cfg_.causal_action_loss) {
    // Only the steps whose state slot 2t the cut-off r has reached: their
    // key-state tokens saw nothing after them. Each window's kept steps
    // carry its whole weight (its valid steps / its kept steps), so the
    // action loss keeps the reference's scale against the key-state loss; a
    // window with none kept adds nothing.
    const auto kept = mask * (2 * step >= b.key_cutoff.unsqueeze(1)).to(torch::kFloat);
    const auto weight = mask.sum(1, true) / kept.sum(1, true).clamp_min(1.0);
    mask = kept * weight;
  }
  const auto per_step = (out.actions - b.actions).pow(2).mean(-1);  // [B, L]
  l.action = (per_step * mask).sum() / (B * static_cast<double>(L));
  l.total = l.action;
  if (cfg_.uses_keys()) {
    l.key = (out.key_states - b.key_states).pow(2).sum() / (B * static_cast<double>(b.key_states.size(1) * b.key_states.size(2)));
    l.total = l.total + cfg_.key_loss_weight * l.key;
  }
  return l;
}

torch::Tensor PolicyNetwork::act(const torch::Tensor& states, const torch::Tensor& actions,
                                 const torch::Tensor& timesteps) {
  torch::NoGradGuard no_grad;
  if (!cfg_.is_transformer()) return bc_->forward(states.select(1, states.size(1) - 1));
  return cotpc_->forward_last(states, actions, timesteps).actions.squeeze(1);
}

}  // namespace ig::policy
