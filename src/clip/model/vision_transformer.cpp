#include "clip/model/vision_transformer.h"

namespace ig::clip {

VisionTransformer::VisionTransformer(const ClipConfig& c) {
  const int64_t w = c.vision_width, grid = c.image_resolution / c.vision_patch_size;
  conv1 = register_module(
      "conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(3, w, c.vision_patch_size).stride(c.vision_patch_size).bias(false)));
  class_embedding = register_parameter("class_embedding", torch::zeros({w}));
  positional_embedding = register_parameter("positional_embedding", torch::zeros({grid * grid + 1, w}));
  ln_pre = register_module("ln_pre", torch::nn::LayerNorm(torch::nn::LayerNormOptions({w}).eps(c.layer_norm_eps)));
  transformer = register_module("transformer",
                                Transformer(w, c.vision_layers.at(0), c.vision_heads, c.activation, c.layer_norm_eps));
  ln_post = register_module("ln_post", torch::nn::LayerNorm(torch::nn::LayerNormOptions({w}).eps(c.layer_norm_eps)));
  proj = register_parameter("proj", torch::zeros({w, c.embed_dim}));
}

torch::Tensor VisionTransformer::forward(const torch::Tensor& image) {
  torch::Tensor x = conv1->forward(image);                      // [B, W, g, g]
  x = x.reshape({x.size(0), x.size(1), -1}).permute({0, 2, 1});  // [B, g*g, W]
  torch::Tensor cls = class_embedding.expand({x.size(0), 1, x.size(2)});
  x = torch::cat({cls, x}, 1) + positional_embedding;
  x = transformer->forward(ln_pre->forward(x));
  return torch::matmul(ln_post->forward(x.select(1, 0)), proj);
}

}  // namespace ig::clip
