#pragma once
// CLIP's ViT image encoder (OpenAI clip/model.py VisionTransformer):
// conv1 patch embedding (no bias), class token, learned positional
// embedding, ln_pre, transformer, ln_post on the class token, proj.
#include "clip/model/clip_config.h"
#include "clip/model/transformer.h"
#include "clip/model/vision_tower.h"

namespace ig::clip {

struct VisionTransformer : VisionTower {
  explicit VisionTransformer(const ClipConfig& cfg);
  torch::Tensor forward(const torch::Tensor& image) override;

  torch::nn::Conv2d conv1{nullptr};
  torch::Tensor class_embedding, positional_embedding, proj;
  torch::nn::LayerNorm ln_pre{nullptr}, ln_post{nullptr};
  Transformer transformer{nullptr};
};

}  // namespace ig::clip
