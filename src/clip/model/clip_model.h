#pragma once
// A CLIP model (OpenAI clip/model.py CLIP): an image tower, the text
// transformer and the learned logit scale, with OpenAI's state_dict names
// (visual.*, token_embedding.weight, positional_embedding, transformer.*,
// ln_final.*, text_projection, logit_scale). Built from a ClipConfig and
// filled from a state dict tensor by tensor; a missing or mis-shaped
// tensor is an ig::Error naming it. Inference only, float32, CPU.
#include <memory>
#include <string>

#include "clip/model/clip_config.h"
#include "clip/model/transformer.h"
#include "clip/model/vision_tower.h"

namespace ig::clip {

struct ClipModelImpl : torch::nn::Module {
  explicit ClipModelImpl(const ClipConfig& cfg);

  // image [B, 3, R, R] preprocessed -> [B, embed] (unnormalised)
  torch::Tensor encode_image(const torch::Tensor& image);
  // tokens [B, context] int64 (or int32) -> [B, embed] (unnormalised),
  // pooled at the first position of each row's largest id (end-of-text).
  torch::Tensor encode_text(const torch::Tensor& tokens);
  // logits_per_image [B_img, B_txt] = exp(logit_scale) * cos(image, text)
  torch::Tensor logits_per_image(const torch::Tensor& image, const torch::Tensor& tokens);

  // Copies every parameter and buffer from sd (converted to float32).
  // Names the model does not have are ignored only if listed as harmless
  // (OpenAI archives' input_resolution/context_length/vocab_size, BatchNorm
  // num_batches_tracked); any other extra name is an error, as in
  // build_model's strict load_state_dict.
  void load(const StateDict& sd, const std::string& where);

  ClipConfig cfg;
  std::shared_ptr<VisionTower> visual;
  torch::nn::Embedding token_embedding{nullptr};
  torch::Tensor positional_embedding, text_projection, logit_scale;
  Transformer transformer{nullptr};
  torch::nn::LayerNorm ln_final{nullptr};
  torch::Tensor causal_mask;  // [context, context], -inf above the diagonal (not a buffer: not in state dicts)
};
TORCH_MODULE(ClipModel);

}  // namespace ig::clip
