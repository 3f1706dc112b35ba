#include "policy/model/cotpc_model.h"

#include <limits>

namespace ig::policy {

torch::nn::Sequential make_mlp(int64_t in, const std::vector<int64_t>& hidden, int64_t out) {
  torch::nn::Sequential net;
  int64_t d = in;
  for (int64_t h : hidden) {
    net->push_back(torch::nn::Linear(d, h));
    net->push_back(torch::nn::ReLU());
    d = h;
  }
  net->push_back(torch::nn::Linear(d, out));
  return net;
}

void init_reference_weights(torch::nn::Module& m) {
  torch::NoGradGuard no_grad;
  for (auto& sub : m.modules(/*include_self=*/false)) {  // called from constructors: self is no Linear anyway
    if (auto* lin = sub->as<torch::nn::Linear>()) {
      lin->weight.normal_(0.0, 0.02);
      if (lin->bias.defined()) lin->bias.zero_();
    } else if (auto* lnorm = sub->as<torch::nn::LayerNorm>()) {
      lnorm->weight.fill_(1.0);
      lnorm->bias.zero_();
    }
  }
}

CotpcImpl::CotpcImpl(const PolicyConfig& c) : cfg_(c), K_(c.uses_keys() ? c.num_keys : 0) {
  const int64_t C = c.embed;
  local_pos_emb = register_parameter("local_pos_emb", torch::zeros({1, c.context, C}));
  global_pos_emb = register_parameter("global_pos_emb", torch::zeros({1, c.max_timestep, C}));
  if (K_ > 0) key_state_pos_emb = register_parameter("key_state_pos_emb", torch::zeros({1, K_, C}));
  drop = register_module("drop", torch::nn::Dropout(c.dropout));
  // The reference wraps its blocks as blocks.block_list.<i>.
  auto blocks_holder = std::make_shared<torch::nn::Module>();
  block_list = blocks_holder->register_module("block_list", torch::nn::ModuleList());
  for (int64_t i = 0; i < c.layers; ++i) {
    blocks_.push_back(GptBlock(C, c.heads, c.dropout));
    block_list->push_back(blocks_.back());
  }
  register_module("blocks", blocks_holder);
  state_encoder = register_module("state_encoder", Mlp(c.state_dim, std::vector<int64_t>{c.encoder_hidden}, C));
  action_encoder = register_module("action_encoder", Mlp(c.action_dim, std::vector<int64_t>{c.encoder_hidden}, C));
  ln = register_module("ln", torch::nn::LayerNorm(torch::nn::LayerNormOptions({C})));
  action_predictor = register_module("action_predictor", Mlp(C, std::vector<int64_t>{256, 256}, c.action_dim));
  if (K_ > 0) {
    key_state_predictors = register_module("key_state_predictors", torch::nn::ModuleList());
    key_state_predictors->push_back(Mlp(C, std::vector<int64_t>{c.key_decoder_hidden}, c.state_dim));
  }
  init_reference_weights(*this);
}

int64_t CotpcImpl::parameter_count_without_global_table() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n - global_pos_emb.numel();
}

torch::Tensor CotpcImpl::attention_mask(const torch::Tensor& key_cutoff, int64_t slots) const {
  const int64_t T = K_ + slots, B = key_cutoff.size(0);
  const float inf = std::numeric_limits<float>::infinity();
  const auto cols = torch::arange(T, torch::kLong);
  // s/a rows: causal (a row sees itself and everything before, so every
  // key-state token).
  auto mask = torch::zeros({T, T}).masked_fill(cols.unsqueeze(0) > cols.unsqueeze(1), -inf);
  mask = mask.unsqueeze(0).unsqueeze(0).repeat({B, 1, 1, 1});
  if (K_ > 0) {
    // Key-state rows: columns 0 .. K + r (the reference's key_state_mask).
    const auto hidden = cols.unsqueeze(0) > (key_cutoff.unsqueeze(1) + K_);  // [B, T]
    const auto key_rows = torch::zeros({B, T}).masked_fill(hidden, -inf);
    mask.slice(2, 0, K_).copy_(key_rows.view({B, 1, 1, T}).expand({B, 1, K_, T}));
    if (cfg_.key_gate) {
      // PolicyConfig::key_gate: s/a rows before the cut-off (slot j < r) do
      // not see the key-state columns, which hold slots up to r.
      const auto before = torch::arange(slots, torch::kLong).unsqueeze(0) < key_cutoff.unsqueeze(1);  // [B, slots]
      mask.slice(2, K_, T).slice(3, 0, K_).masked_fill_(before.view({B, 1, slots, 1}).expand({B, 1, slots, K_}),
                                                      -inf);
    }
  }
  return mask;
}

torch::Tensor CotpcImpl::embed_tokens(const torch::Tensor& states, const torch::Tensor& actions,
                                      const torch::Tensor& timesteps, int64_t slots) {
  const int64_t B = states.size(0), L = states.size(1), C = cfg_.embed, ctx = cfg_.context;
  const auto s = state_encoder->forward(states);  // [B, L, C]
  torch::Tensor a;
  if (actions.defined() && L > 1)
    a = action_encoder->forward(actions.slice(1, 0, L - 1));  // a_0 .. a_{L-2}
  else
    a = torch::zeros({B, L - 1, C});
  // Interleave s_0, a_0, ..., s_{L-1}, (zero), then zero-fill to 2·context.
  auto tokens = torch::stack({s, torch::cat({a, torch::zeros({B, 1, C})}, 1)}, 2).reshape({B, 2 * L, C});
  if (2 * L < 2 * ctx) tokens = torch::constant_pad_nd(tokens, {0, 0, 0, 2 * ctx - 2 * L});
  tokens = tokens.slice(1, 0, slots);
  const auto global = global_pos_emb.squeeze(0).index_select(0, timesteps).unsqueeze(1);  // [B, 1, C]
  const auto local = local_pos_emb.repeat_interleave(2, 1).slice(1, 0, slots);            // [1, slots, C]
  auto x = tokens + global + local;
  if (K_ > 0) x = torch::cat({key_state_pos_emb.expand({B, K_, C}), x}, 1);
  return drop(x);
}

CotpcOutput CotpcImpl::run(torch::Tensor x, const torch::Tensor& mask, const RowSelection& action_rows) {
  CotpcOutput out;
  const int64_t n = static_cast<int64_t>(blocks_.size());
  for (int64_t i = 0; i < n; ++i) {
    // The last block computes only the rows the action head reads, unless
    // the key-state head needs its key-state rows too.
    const bool last = i == n - 1 && !(K_ > 0 && cfg_.key_state_layer == i);
    x = blocks_[i]->forward(x, mask, last ? action_rows : RowSelection{});
    if (K_ > 0 && i == cfg_.key_state_layer)
      out.key_states = key_state_predictors[0]->as<MlpImpl>()->forward(x.slice(1, 0, K_));
    if (i == n - 1 && !last) x = action_rows.apply(x, 1);
  }
  out.actions = action_predictor->forward(ln(x));
  return out;
}

CotpcOutput CotpcImpl::forward(const torch::Tensor& states, const torch::Tensor& actions,
                               const torch::Tensor& timesteps, const torch::Tensor& key_cutoff) {
  const int64_t L = states.size(1), slots = 2 * cfg_.context;
  auto x = embed_tokens(states, actions, timesteps, slots);
  return run(x, attention_mask(key_cutoff, slots), RowSelection{K_, K_ + 2 * L, 2});
}

CotpcOutput CotpcImpl::forward_last(const torch::Tensor& states, const torch::Tensor& actions,
                                    const torch::Tensor& timesteps) {
  const int64_t L = states.size(1), slots = 2 * L - 1;
  auto x = embed_tokens(states, actions, timesteps, slots);
  const auto cutoff = torch::full({1}, 2 * (L - 1), torch::kLong);
  const auto mask = attention_mask(cutoff, slots);  // one mask for the whole batch
  return run(x, mask, RowSelection{K_ + 2 * (L - 1), K_ + 2 * L - 1, 1});
}

}  // namespace ig::policy
