#include "policy/model/gpt_block.h"

#include <cmath>

namespace ig::policy {

CausalSelfAttentionImpl::CausalSelfAttentionImpl(int64_t embed, int64_t heads, double dropout) : heads_(heads) {
  key = register_module("key", torch::nn::Linear(embed, embed));
  query = register_module("query", torch::nn::Linear(embed, embed));
  value = register_module("value", torch::nn::Linear(embed, embed));
  proj = register_module("proj", torch::nn::Linear(embed, embed));
  attn_drop = register_module("attn_drop", torch::nn::Dropout(dropout));
  resid_drop = register_module("resid_drop", torch::nn::Dropout(dropout));
}

torch::Tensor CausalSelfAttentionImpl::forward(const torch::Tensor& h, const torch::Tensor& hq,
                                               const torch::Tensor& mask) {
  const int64_t B = h.size(0), T = h.size(1), C = h.size(2), Tq = hq.size(1), d = C / heads_;
  auto split = [&](const torch::Tensor& t, int64_t n) { return t.view({B, n, heads_, d}).transpose(1, 2); };
  // The projections share their input: one product with the stacked weights
  // reads it once (q from the selected rows only when rows are selected).
  torch::Tensor q, k, v;
  if (Tq == T && hq.is_same(h)) {
    const auto qkv = torch::linear(h, torch::cat({query->weight, key->weight, value->weight}),
                                   torch::cat({query->bias, key->bias, value->bias}))
                         .chunk(3, -1);
    q = qkv[0], k = qkv[1], v = qkv[2];
  } else {
    const auto kv = torch::linear(h, torch::cat({key->weight, value->weight}), torch::cat({key->bias, value->bias}))
                        .chunk(2, -1);
    k = kv[0], v = kv[1];
    q = query(hq);
  }
  k = split(k, T);                                                // [B, nh, T, d]
  v = split(v, T);                                                // [B, nh, T, d]
  q = split(q, Tq) * (1.0 / std::sqrt(static_cast<double>(d)));  // [B, nh, Tq, d]
  auto att = torch::matmul(q, k.transpose(-2, -1));               // [B, nh, Tq, T]
  att.add_(mask);
  att = attn_drop(torch::softmax(att, -1));
  const auto y = torch::matmul(att, v).transpose(1, 2).reshape({B, Tq, C});
  return resid_drop(proj(y));
}

GptBlockImpl::GptBlockImpl(int64_t embed, int64_t heads, double dropout) {
  ln1 = register_module("ln1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({embed})));
  ln2 = register_module("ln2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({embed})));
  attn = register_module("attn", CausalSelfAttention(embed, heads, dropout));
  mlp = register_module("mlp", torch::nn::Sequential(torch::nn::Linear(embed, 4 * embed), torch::nn::GELU(),
                                                     torch::nn::Linear(4 * embed, embed),
                                                     torch::nn::Dropout(dropout)));
}

torch::Tensor GptBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& mask, const RowSelection& rows) {
  const auto h = ln1(x);
  auto y = rows.apply(x, 1) + attn(h, rows.apply(h, 1), rows.apply(mask, 2));
  return y + mlp->forward(ln2(y));
}

}  // namespace ig::policy
