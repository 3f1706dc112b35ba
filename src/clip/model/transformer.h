#pragma once
// The transformer both CLIP towers share (OpenAI clip/model.py
// ResidualAttentionBlock / Transformer), with submodule and parameter names
// equal to OpenAI's state_dict names so weights load by name:
//   resblocks.N.{ln_1, attn.{in_proj_weight, in_proj_bias, out_proj}, ln_2,
//   mlp.{c_fc, c_proj}}.
// Activations are batch-first [B, L, W] (OpenAI permutes to [L, B, W]; the
// arithmetic per token is the same).
#include <torch/torch.h>

#include "clip/model/clip_config.h"

namespace ig::clip {

// QuickGELU, x * sigmoid(1.702 x): what OpenAI's CLIP was trained with.
torch::Tensor quick_gelu(const torch::Tensor& x);

// Multi-head self-attention from packed in-projection weights
// ([3W, W] rows q, k, v), as torch.nn.MultiheadAttention computes it.
struct PackedAttentionImpl : torch::nn::Module {
  PackedAttentionImpl(int64_t width, int64_t heads);
  // x [B, L, W]; mask additive [L, L] or undefined.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask);
  int64_t heads;
  torch::Tensor in_proj_weight, in_proj_bias;
  torch::nn::Linear out_proj{nullptr};
};
TORCH_MODULE(PackedAttention);

struct MlpImpl : torch::nn::Module {
  MlpImpl(int64_t width, Activation act);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear c_fc{nullptr}, c_proj{nullptr};
  Activation act;
};
TORCH_MODULE(Mlp);

struct ResidualAttentionBlockImpl : torch::nn::Module {
  ResidualAttentionBlockImpl(int64_t width, int64_t heads, Activation act, double eps);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask);
  torch::nn::LayerNorm ln_1{nullptr}, ln_2{nullptr};
  PackedAttention attn{nullptr};
  Mlp mlp{nullptr};
};
TORCH_MODULE(ResidualAttentionBlock);

struct TransformerImpl : torch::nn::Module {
  TransformerImpl(int64_t width, int64_t layers, int64_t heads, Activation act, double eps);
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& mask = {});
  torch::nn::ModuleList resblocks;
};
TORCH_MODULE(Transformer);

}  // namespace ig::clip
