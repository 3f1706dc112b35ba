#pragma once
// What CLIP needs of an image encoder: [B, 3, R, R] normalised pixels in,
// [B, embed_dim] unnormalised features out. Implemented by the ViT
// (vision_transformer.h) and the ModifiedResNet (modified_resnet.h).
#include <torch/torch.h>

namespace ig::clip {

struct VisionTower : torch::nn::Module {
  virtual torch::Tensor forward(const torch::Tensor& image) = 0;
};

}  // namespace ig::clip
