#include "clip/model/modified_resnet.h"

#include <cmath>

namespace ig::clip {

namespace {
namespace F = torch::nn::functional;
torch::nn::Conv2d conv(int64_t in, int64_t out, int64_t k, int64_t stride = 1, int64_t pad = 0) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, k).stride(stride).padding(pad).bias(false));
}
torch::Tensor avg_pool(const torch::Tensor& x, int64_t k) { return F::avg_pool2d(x, F::AvgPool2dFuncOptions(k)); }
}  // namespace

BottleneckImpl::BottleneckImpl(int64_t inplanes, int64_t planes, int64_t stride_) : stride(stride_) {
  conv1 = register_module("conv1", conv(inplanes, planes, 1));
  bn1 = register_module("bn1", torch::nn::BatchNorm2d(planes));
  conv2 = register_module("conv2", conv(planes, planes, 3, 1, 1));
  bn2 = register_module("bn2", torch::nn::BatchNorm2d(planes));
  conv3 = register_module("conv3", conv(planes, planes * 4, 1));
  bn3 = register_module("bn3", torch::nn::BatchNorm2d(planes * 4));
  if (stride > 1 || inplanes != planes * 4) {
    downsample = register_module("downsample", std::make_shared<torch::nn::Module>());
    down_conv = downsample->register_module("0", conv(inplanes, planes * 4, 1));
    down_bn = downsample->register_module("1", torch::nn::BatchNorm2d(planes * 4));
  }
}

torch::Tensor BottleneckImpl::forward(const torch::Tensor& x) {
  torch::Tensor out = torch::relu(bn1->forward(conv1->forward(x)));
  out = torch::relu(bn2->forward(conv2->forward(out)));
  if (stride > 1) out = avg_pool(out, stride);
  out = bn3->forward(conv3->forward(out));
  torch::Tensor identity = x;
  if (downsample) identity = down_bn->forward(down_conv->forward(stride > 1 ? avg_pool(x, stride) : x));
  return torch::relu(out + identity);
}

AttentionPool2dImpl::AttentionPool2dImpl(int64_t spacial_dim, int64_t embed_dim, int64_t heads_, int64_t output_dim)
    : heads(heads_) {
  positional_embedding = register_parameter("positional_embedding", torch::zeros({spacial_dim * spacial_dim + 1, embed_dim}));
  k_proj = register_module("k_proj", torch::nn::Linear(embed_dim, embed_dim));
  q_proj = register_module("q_proj", torch::nn::Linear(embed_dim, embed_dim));
  v_proj = register_module("v_proj", torch::nn::Linear(embed_dim, embed_dim));
  c_proj = register_module("c_proj", torch::nn::Linear(embed_dim, output_dim));
}

torch::Tensor AttentionPool2dImpl::forward(const torch::Tensor& x0) {
  const int64_t B = x0.size(0), C = x0.size(1), D = C / heads;
  torch::Tensor x = x0.flatten(2).permute({0, 2, 1});      // [B, HW, C]
  x = torch::cat({x.mean(1, true), x}, 1) + positional_embedding;  // [B, HW+1, C]
  const int64_t L = x.size(1);
  // Only the mean token queries (F.multi_head_attention_forward with
  // query = x[:1] and separate q/k/v projections).
  torch::Tensor q = q_proj->forward(x.narrow(1, 0, 1)).reshape({B, 1, heads, D}).transpose(1, 2).reshape({B * heads, 1, D});
  torch::Tensor k = k_proj->forward(x).reshape({B, L, heads, D}).transpose(1, 2).reshape({B * heads, L, D});
  torch::Tensor v = v_proj->forward(x).reshape({B, L, heads, D}).transpose(1, 2).reshape({B * heads, L, D});
  q = q / std::sqrt(static_cast<double>(D));
  torch::Tensor out = torch::bmm(torch::softmax(torch::bmm(q, k.transpose(1, 2)), -1), v);  // [B*H, 1, D]
  out = out.reshape({B, heads, D}).reshape({B, C});
  return c_proj->forward(out);
}

ModifiedResNet::ModifiedResNet(const ClipConfig& c) {
  const int64_t w = c.vision_width;
  conv1 = register_module("conv1", conv(3, w / 2, 3, 2, 1));
  bn1 = register_module("bn1", torch::nn::BatchNorm2d(w / 2));
  conv2 = register_module("conv2", conv(w / 2, w / 2, 3, 1, 1));
  bn2 = register_module("bn2", torch::nn::BatchNorm2d(w / 2));
  conv3 = register_module("conv3", conv(w / 2, w, 3, 1, 1));
  bn3 = register_module("bn3", torch::nn::BatchNorm2d(w));
  int64_t inplanes = w;
  for (int s = 0; s < 4; ++s) {
    const int64_t planes = w << s, stride = s == 0 ? 1 : 2;
    torch::nn::ModuleList blocks;
    for (int64_t b = 0; b < c.vision_layers.at(s); ++b) {
      blocks->push_back(Bottleneck(inplanes, planes, b == 0 ? stride : 1));
      inplanes = planes * 4;
    }
    layers.push_back(register_module("layer" + std::to_string(s + 1), blocks));
  }
  attnpool = register_module("attnpool", AttentionPool2d(c.image_resolution / 32, w * 32, c.vision_heads, c.embed_dim));
}

torch::Tensor ModifiedResNet::forward(const torch::Tensor& image) {
  torch::Tensor x = torch::relu(bn1->forward(conv1->forward(image)));
  x = torch::relu(bn2->forward(conv2->forward(x)));
  x = torch::relu(bn3->forward(conv3->forward(x)));
  x = avg_pool(x, 2);
  for (auto& stage : layers)
    for (const auto& m : *stage) x = m->as<BottleneckImpl>()->forward(x);
  return attnpool->forward(x);
}

}  // namespace ig::clip
