#include "clip/model/transformer.h"

#include <cmath>

namespace ig::clip {

torch::Tensor quick_gelu(const torch::Tensor& x) { return x * torch::sigmoid(1.702 * x); }

PackedAttentionImpl::PackedAttentionImpl(int64_t width, int64_t heads_) : heads(heads_) {
  in_proj_weight = register_parameter("in_proj_weight", torch::empty({3 * width, width}));
  in_proj_bias = register_parameter("in_proj_bias", torch::zeros({3 * width}));
  out_proj = register_module("out_proj", torch::nn::Linear(width, width));
}

torch::Tensor PackedAttentionImpl::forward(const torch::Tensor& x, const torch::Tensor& mask) {
  const int64_t B = x.size(0), L = x.size(1), W = x.size(2), D = W / heads;
  auto qkv = torch::nn::functional::linear(x, in_proj_weight, in_proj_bias).chunk(3, -1);
  // [B, L, W] -> [B*H, L, D], the layout torch's MHA uses for its bmm.
  auto split = [&](const torch::Tensor& t) {
    return t.reshape({B, L, heads, D}).transpose(1, 2).reshape({B * heads, L, D});
  };
  // Like torch.nn.functional.multi_head_attention_forward: q scaled first.
  torch::Tensor q = split(qkv[0]) / std::sqrt(static_cast<double>(D));
  torch::Tensor k = split(qkv[1]), v = split(qkv[2]);
  torch::Tensor scores = mask.defined() ? torch::baddbmm(mask, q, k.transpose(1, 2)) : torch::bmm(q, k.transpose(1, 2));
  torch::Tensor out = torch::bmm(torch::softmax(scores, -1), v);
  out = out.reshape({B, heads, L, D}).transpose(1, 2).reshape({B, L, W});
  return out_proj->forward(out);
}

MlpImpl::MlpImpl(int64_t width, Activation act_) : act(act_) {
  c_fc = register_module("c_fc", torch::nn::Linear(width, 4 * width));
  c_proj = register_module("c_proj", torch::nn::Linear(4 * width, width));
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) {
  torch::Tensor h = c_fc->forward(x);
  h = act == Activation::kQuickGelu ? quick_gelu(h) : torch::gelu(h);
  return c_proj->forward(h);
}

ResidualAttentionBlockImpl::ResidualAttentionBlockImpl(int64_t width, int64_t heads, Activation act, double eps) {
  ln_1 = register_module("ln_1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({width}).eps(eps)));
  attn = register_module("attn", PackedAttention(width, heads));
  ln_2 = register_module("ln_2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({width}).eps(eps)));
  mlp = register_module("mlp", Mlp(width, act));
}

torch::Tensor ResidualAttentionBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& mask) {
  torch::Tensor h = x + attn->forward(ln_1->forward(x), mask);
  return h + mlp->forward(ln_2->forward(h));
}

TransformerImpl::TransformerImpl(int64_t width, int64_t layers, int64_t heads, Activation act, double eps) {
  resblocks = register_module("resblocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < layers; ++i) resblocks->push_back(ResidualAttentionBlock(width, heads, act, eps));
}

torch::Tensor TransformerImpl::forward(torch::Tensor x, const torch::Tensor& mask) {
  for (const auto& m : *resblocks) x = m->as<ResidualAttentionBlockImpl>()->forward(x, mask);
  return x;
}

}  // namespace ig::clip
