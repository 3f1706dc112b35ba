#include "clip/training/text_forward.h"

#include "core/error.h"

namespace ig::clip {

torch::Tensor encode_text_trimmed(ClipModelImpl& m, const torch::Tensor& tokens0) {
  if (tokens0.dim() != 2 || tokens0.size(1) != m.cfg.context_length)
    fail("encode_text", "tokens", "expected [B, " + std::to_string(m.cfg.context_length) + "], got " + c10::str(tokens0.sizes()));
  const torch::Tensor tokens = tokens0.to(torch::kInt64).contiguous();
  const int64_t B = tokens.size(0), L = tokens.size(1);
  torch::Tensor idx = torch::empty({B}, torch::kInt64);
  const int64_t* t = tokens.data_ptr<int64_t>();
  int64_t used = 1;
  for (int64_t b = 0; b < B; ++b) {
    int64_t best = 0;
    for (int64_t i = 1; i < L; ++i)
      if (t[b * L + i] > t[b * L + best]) best = i;
    idx[b] = best;
    used = std::max(used, best + 1);
  }
  using torch::indexing::Slice;
  torch::Tensor x = m.token_embedding->forward(tokens.index({Slice(), Slice(0, used)})) +
                    m.positional_embedding.index({Slice(0, used)});
  x = m.transformer->forward(x, m.causal_mask.index({Slice(0, used), Slice(0, used)}));
  x = m.ln_final->forward(x);
  return torch::matmul(x.index({torch::arange(B), idx}), m.text_projection);
}

}  // namespace ig::clip
