#include "ground/ksl_net.h"

#include <cmath>

namespace ig::ground {

KslNetImpl::KslNetImpl(const KslNetOptions& o) : opt_(o) {
  TORCH_CHECK(o.state_dim > 0 && o.concept_dim > 0 && o.length > 0, "KslNet: dimensions must be positive");
  TORCH_CHECK(o.kernel % 2 == 1 && o.conv_layers >= 1, "KslNet: odd kernel and >= 1 conv layer required");
  const int64_t pad = o.kernel / 2;
  state_conv = register_module(
      "state_conv", torch::nn::Conv1d(torch::nn::Conv1dOptions(o.state_dim + kPositionChannels, o.width, o.kernel)
                                          .padding(pad)));
  concept_proj = register_module("concept_proj",
                                 torch::nn::Linear(torch::nn::LinearOptions(o.concept_dim, o.width).bias(false)));
  convs = register_module("convs", torch::nn::ModuleList());
  for (int64_t l = 1; l < o.conv_layers; ++l)
    convs->push_back(torch::nn::Conv1d(torch::nn::Conv1dOptions(o.width, o.width, o.kernel).padding(pad)));
  fc1 = register_module("fc1", torch::nn::Linear(o.width, o.mlp_width));
  fc2 = register_module("fc2", torch::nn::Linear(o.mlp_width, o.length));
  drop = register_module("drop", torch::nn::Dropout(o.dropout));
  // A full-kernel concept weight is summed over taps; a Linear of the same
  // fan-in is the same function with fewer parameters. Scale its init like
  // the conv's (fan-in (Q+3+P)·kernel) so e_k does not dominate at start.
  {
    torch::NoGradGuard ng;
    const double fan_in = static_cast<double>((o.state_dim + kPositionChannels + o.concept_dim) * o.kernel);
    const double bound = std::sqrt(1.0 / fan_in) * o.kernel;  // kernel taps summed
    concept_proj->weight.uniform_(-bound, bound);
  }
  auto u = o.length > 1 ? torch::linspace(0.0, 1.0, o.length) : torch::zeros({1});
  position_ = register_buffer("position", torch::stack({u, torch::sin(M_PI * u), torch::cos(M_PI * u)}));
}

torch::Tensor KslNetImpl::forward(const torch::Tensor& features, const torch::Tensor& concepts) {
  TORCH_CHECK(features.dim() == 3 && features.size(1) == opt_.length && features.size(2) == opt_.state_dim,
              "KslNet: features must be [B, T, Q] with T=", opt_.length, " Q=", opt_.state_dim);
  TORCH_CHECK(concepts.dim() == 2 && concepts.size(1) == opt_.concept_dim, "KslNet: concepts must be [K, P]");
  const int64_t B = features.size(0), K = concepts.size(0), T = opt_.length;
  auto x = torch::cat({features.transpose(1, 2), position_.unsqueeze(0).expand({B, kPositionChannels, T})}, 1);
  auto hs = state_conv->forward(x);             // [B, W, T], once per trajectory
  auto he = concept_proj->forward(concepts);    // [K, W], once per concept
  auto h = torch::relu(hs.unsqueeze(1) + he.unsqueeze(0).unsqueeze(-1));  // [B, K, W, T]
  h = h.reshape({B * K, opt_.width, T});
  for (const auto& m : *convs) h = torch::relu(m->as<torch::nn::Conv1d>()->forward(h));
  auto pooled = std::get<0>(h.max(/*dim=*/2));  // [B*K, W]
  auto z = drop->forward(torch::relu(fc1->forward(drop->forward(pooled))));
  return fc2->forward(z).view({B, K, T});
}

int64_t KslNetImpl::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

}  // namespace ig::ground
