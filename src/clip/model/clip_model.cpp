#include "clip/model/clip_model.h"

#include <limits>

#include "clip/model/modified_resnet.h"
#include "clip/model/vision_transformer.h"
#include "core/error.h"

namespace ig::clip {

namespace {
bool ends_with(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}
bool harmless_extra(const std::string& name) {
  return name == "input_resolution" || name == "context_length" || name == "vocab_size" ||
         ends_with(name, "num_batches_tracked");
}
}  // namespace

ClipModelImpl::ClipModelImpl(const ClipConfig& c) : cfg(c) {
  if (c.vit) visual = register_module("visual", std::make_shared<VisionTransformer>(c));
  else visual = register_module("visual", std::make_shared<ModifiedResNet>(c));
  const int64_t w = c.transformer_width;
  transformer = register_module("transformer", Transformer(w, c.transformer_layers, c.transformer_heads, c.activation,
                                                           c.layer_norm_eps));
  token_embedding = register_module("token_embedding", torch::nn::Embedding(c.vocab_size, w));
  positional_embedding = register_parameter("positional_embedding", torch::zeros({c.context_length, w}));
  ln_final = register_module("ln_final", torch::nn::LayerNorm(torch::nn::LayerNormOptions({w}).eps(c.layer_norm_eps)));
  text_projection = register_parameter("text_projection", torch::zeros({w, c.embed_dim}));
  logit_scale = register_parameter("logit_scale", torch::zeros({}));
  causal_mask = torch::full({c.context_length, c.context_length}, -std::numeric_limits<float>::infinity()).triu(1);
  for (auto& p : parameters()) p.set_requires_grad(false);
}

torch::Tensor ClipModelImpl::encode_image(const torch::Tensor& image) {
  if (image.dim() != 4 || image.size(1) != 3 || image.size(2) != cfg.image_resolution ||
      image.size(3) != cfg.image_resolution)
    fail("encode_image", "image", "expected [B, 3, " + std::to_string(cfg.image_resolution) + ", " +
                                      std::to_string(cfg.image_resolution) + "], got " + c10::str(image.sizes()));
  return visual->forward(image.to(torch::kFloat32));
}

torch::Tensor ClipModelImpl::encode_text(const torch::Tensor& tokens0) {
  if (tokens0.dim() != 2 || tokens0.size(1) != cfg.context_length)
    fail("encode_text", "tokens", "expected [B, " + std::to_string(cfg.context_length) + "], got " + c10::str(tokens0.sizes()));
  torch::Tensor tokens = tokens0.to(torch::kInt64);
  torch::Tensor x = token_embedding->forward(tokens) + positional_embedding;
  x = ln_final->forward(transformer->forward(x, causal_mask));
  // End-of-text pooling: first position of the row maximum (torch.argmax on
  // CPU returns the first; spelled out so it does not depend on that).
  const int64_t B = tokens.size(0), L = tokens.size(1);
  torch::Tensor idx = torch::empty({B}, torch::kInt64);
  auto t = tokens.accessor<int64_t, 2>();
  for (int64_t b = 0; b < B; ++b) {
    int64_t best = 0;
    for (int64_t i = 1; i < L; ++i)
      if (t[b][i] > t[b][best]) best = i;
    idx[b] = best;
  }
  torch::Tensor pooled = x.index({torch::arange(B), idx});
  return torch::matmul(pooled, text_projection);
}

torch::Tensor ClipModelImpl::logits_per_image(const torch::Tensor& image, const torch::Tensor& tokens) {
  torch::Tensor im = encode_image(image), tx = encode_text(tokens);
  im = im / im.norm(2, 1, true);
  tx = tx / tx.norm(2, 1, true);
  return logit_scale.exp() * torch::matmul(im, tx.t());
}

void ClipModelImpl::load(const StateDict& sd, const std::string& where) {
  torch::NoGradGuard no_grad;
  size_t used = 0;
  auto copy_in = [&](const std::string& name, torch::Tensor& dst) {
    auto it = sd.find(name);
    if (it == sd.end()) fail(where, name, "missing tensor (expected shape " + c10::str(dst.sizes()) + ")");
    if (it->second.sizes() != dst.sizes())
      fail(where, name, "expected shape " + c10::str(dst.sizes()) + ", got " + c10::str(it->second.sizes()));
    dst.copy_(it->second.to(torch::kFloat32));
    ++used;
  };
  for (auto& p : named_parameters(true)) copy_in(p.key(), p.value());
  for (auto& b : named_buffers(true))
    if (!harmless_extra(b.key())) copy_in(b.key(), b.value());  // BatchNorm's counter: unused at inference
  if (used != sd.size())
    for (const auto& [name, t] : sd) {
      if (harmless_extra(name)) continue;
      if (!named_parameters(true).contains(name) && !named_buffers(true).contains(name))
        fail(where, name, "unexpected tensor for the inferred architecture (" + cfg.describe() + ")");
    }
  eval();  // BatchNorm uses its running statistics
}

}  // namespace ig::clip
