#pragma once
// One pre-LayerNorm GPT block as the reference CoTPC has it: multi-head
// self-attention with separate query/key/value Linear layers (bias), an
// output projection, then an MLP C->4C->C with exact GELU; residuals around
// both. Module names match the reference's state-dict names (ln1, ln2,
// attn.key/query/value/proj, mlp.0/mlp.2) so its checkpoints load.
//
// Three things differ from the reference's code but not its maths:
//  - the query/key/value products share one pass over their input (the
//    three weight matrices stacked for the product; the parameters stay
//    three Linear layers, as the reference's);
//  - the mask is additive (0 / -inf, [B or 1, 1, Tq, T]) and added in place,
//    and the 1/sqrt(d) scale is applied to q before the product: the
//    reference makes four full [B, heads, T, T] passes (scale, two
//    masked_fills, the mask itself) where this makes one;
//  - `rows` selects which query rows to compute. Keys and values always come
//    from every row; a row's output depends only on its own query, so
//    computing a subset gives exactly those rows of the full result. The
//    last block needs only the rows the action head reads.
#include <torch/torch.h>

namespace ig::policy {

// A strided selection of token rows: [start, stop) every `step`; stop < 0
// means "all rows" (no selection).
struct RowSelection {
  int64_t start = 0, stop = -1, step = 1;
  bool all() const { return stop < 0; }
  torch::Tensor apply(const torch::Tensor& x, int64_t dim) const {
    return all() ? x : x.slice(dim, start, stop, step);
  }
};

class CausalSelfAttentionImpl : public torch::nn::Module {
 public:
  CausalSelfAttentionImpl(int64_t embed, int64_t heads, double dropout);
  // h [B, T, C] (normalised input, all rows), hq = the query rows of h
  // [B, Tq, C], mask additive [B|1, 1, Tq, T] -> [B, Tq, C].
  torch::Tensor forward(const torch::Tensor& h, const torch::Tensor& hq, const torch::Tensor& mask);

 private:
  int64_t heads_;
  torch::nn::Linear key{nullptr}, query{nullptr}, value{nullptr}, proj{nullptr};
  torch::nn::Dropout attn_drop{nullptr}, resid_drop{nullptr};
};
TORCH_MODULE(CausalSelfAttention);

class GptBlockImpl : public torch::nn::Module {
 public:
  GptBlockImpl(int64_t embed, int64_t heads, double dropout);
  // x [B, T, C], mask [B|1, 1, T, T] for all rows; returns the selected rows
  // [B, Tq, C] of the block's output.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask, const RowSelection& rows = {});

 private:
  torch::nn::LayerNorm ln1{nullptr}, ln2{nullptr};
  CausalSelfAttention attn{nullptr};
  torch::nn::Sequential mlp{nullptr};
};
TORCH_MODULE(GptBlock);

}  // namespace ig::policy
