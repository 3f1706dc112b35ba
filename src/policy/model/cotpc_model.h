#pragma once
// The CoTPC transformer (reference SeanJia/CoTPC @ 1c971be, src/model.py;
// the facts in ../shared/docs/policy.md) and, with no key-state tokens, the
// reference's DT-style "s+a" model.
//
// Tokens: K learnable key-state tokens, then s_0, a_0, s_1, a_1, ... in a
// buffer of 2·context slots (states at even slots, actions a_0..a_{L-2} at
// odd ones; the window's last action is never an input; unused slots are
// zero). Every s/a slot gets the global position embedding of the window's
// start time and a local one per step (shared by s_i and a_i); key-state
// tokens get neither. s/a tokens are causal and see every key-state token;
// key-state tokens see each other and the s/a tokens up to slot r (training:
// r = 2·randint(0, context) per window; evaluation: the current state).
// With PolicyConfig::key_gate (not the reference) the s/a tokens before slot
// r do not see the key-state tokens.
// Actions are read at the state slots after a final LayerNorm; key states
// from block `key_state_layer`'s outputs at the key-state tokens, without
// LayerNorm.
//
// Parameter names equal the reference's state-dict names.
#include <torch/torch.h>

#include <vector>

#include "policy/model/gpt_block.h"
#include "policy/policy_config.h"

namespace ig::policy {

// Linear/ReLU stack with no activation after the last layer; module indices
// (0, 2, 4, ...) match the reference's `MLP.net`.
torch::nn::Sequential make_mlp(int64_t in, const std::vector<int64_t>& hidden, int64_t out);

// The reference's MLP module: the stack under the name `net`.
class MlpImpl : public torch::nn::Module {
 public:
  MlpImpl(int64_t in, const std::vector<int64_t>& hidden, int64_t out)
      : net(register_module("net", make_mlp(in, hidden, out))) {}
  torch::Tensor forward(const torch::Tensor& x) { return net->forward(x); }

 private:
  torch::nn::Sequential net;
};
TORCH_MODULE(Mlp);

struct CotpcOutput {
  torch::Tensor actions;     // [B, L, A] (every state slot) or [B, 1, A] (forward_last)
  torch::Tensor key_states;  // [B, K, S]; undefined without key-state tokens
};

class CotpcImpl : public torch::nn::Module {
 public:
  explicit CotpcImpl(const PolicyConfig& c);

  // Training form: states [B, L, S] (L <= context), actions [B, L, A] (only
  // a_0..a_{L-2} are inputs) or undefined, timesteps [B] (int64, window
  // start), key_cutoff [B] (int64 r: key-state tokens see s/a slots 0..r).
  // Returns the action prediction at every state slot.
  CotpcOutput forward(const torch::Tensor& states, const torch::Tensor& actions, const torch::Tensor& timesteps,
                      const torch::Tensor& key_cutoff);
  // Evaluation form: the action at the last state only, with key-state tokens
  // seeing everything up to it. Computes only the tokens that output depends
  // on (slots after the last state cannot reach it), so it equals the last
  // row of forward() with key_cutoff = 2(L-1), at a fraction of the cost.
  CotpcOutput forward_last(const torch::Tensor& states, const torch::Tensor& actions, const torch::Tensor& timesteps);

  // Additive attention mask [B, 1, T, T] (0 visible, -inf hidden) over
  // K + slots tokens for per-window cut-offs r [B] (int64).
  torch::Tensor attention_mask(const torch::Tensor& key_cutoff, int64_t slots) const;

  const PolicyConfig& config() const { return cfg_; }
  // Parameters without the global position table (the reference's count
  // depends on max_T through it).
  int64_t parameter_count_without_global_table() const;

 private:
  // Embedded token sequence [B, K + slots, C] for the first `slots` s/a slots.
  torch::Tensor embed_tokens(const torch::Tensor& states, const torch::Tensor& actions,
                             const torch::Tensor& timesteps, int64_t slots);
  CotpcOutput run(torch::Tensor x, const torch::Tensor& mask, const RowSelection& action_rows);

  PolicyConfig cfg_;
  int64_t K_;
  torch::Tensor local_pos_emb, global_pos_emb, key_state_pos_emb;
  Mlp state_encoder{nullptr}, action_encoder{nullptr};
  torch::nn::ModuleList block_list{nullptr};
  std::vector<GptBlock> blocks_;
  torch::nn::LayerNorm ln{nullptr};
  Mlp action_predictor{nullptr};
  torch::nn::ModuleList key_state_predictors{nullptr};
  torch::nn::Dropout drop{nullptr};
};
TORCH_MODULE(Cotpc);


// The reference's initialisation: Linear weights N(0, 0.02), biases 0,
// LayerNorm 1/0 (position tables and key-state tokens are created at 0).
void init_reference_weights(torch::nn::Module& m);

}  // namespace ig::policy
