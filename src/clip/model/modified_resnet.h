#pragma once
// CLIP's ModifiedResNet image encoder (OpenAI clip/model.py): a 3-conv
// stem with average pooling, four stages of Bottleneck blocks whose
// stride-2 downsampling is an average pool before the 1x1 conv
// (anti-aliased), and an attention pool (query = mean token) in place of
// global average pooling. Names follow OpenAI's state dict
// (visual.layer1.0.downsample.0.weight, visual.attnpool.q_proj.weight, ...).
#include "clip/model/clip_config.h"
#include "clip/model/vision_tower.h"

namespace ig::clip {

struct BottleneckImpl : torch::nn::Module {
  BottleneckImpl(int64_t inplanes, int64_t planes, int64_t stride);
  torch::Tensor forward(const torch::Tensor& x);
  int64_t stride;
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr};
  // OpenAI's downsample Sequential is ("-1" AvgPool2d, "0" conv, "1" bn);
  // the pool has no weights, so only "0" and "1" are modules here.
  std::shared_ptr<torch::nn::Module> downsample;
  torch::nn::Conv2d down_conv{nullptr};
  torch::nn::BatchNorm2d down_bn{nullptr};
};
TORCH_MODULE(Bottleneck);

struct AttentionPool2dImpl : torch::nn::Module {
  AttentionPool2dImpl(int64_t spacial_dim, int64_t embed_dim, int64_t heads, int64_t output_dim);
  torch::Tensor forward(const torch::Tensor& x);  // [B, C, H, W] -> [B, output_dim]
  int64_t heads;
  torch::Tensor positional_embedding;
  torch::nn::Linear q_proj{nullptr}, k_proj{nullptr}, v_proj{nullptr}, c_proj{nullptr};
};
TORCH_MODULE(AttentionPool2d);

struct ModifiedResNet : VisionTower {
  explicit ModifiedResNet(const ClipConfig& cfg);
  torch::Tensor forward(const torch::Tensor& image) override;
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr};
  std::vector<torch::nn::ModuleList> layers;  // layer1..layer4
  AttentionPool2d attnpool{nullptr};
};

}  // namespace ig::clip
