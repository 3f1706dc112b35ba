#include "ground/ksl/ksl_net.h"

#include <cmath>

#include "core/error.h"

namespace ig::ground {

KslHead parse_ksl_head(const std::string& name) {
  if (name == "mlp") return KslHead::Mlp;
  if (name == "conv") return KslHead::Conv;
  fail("--head", "must be mlp or conv, got '" + name + "'");
}

std::string ksl_head_name(KslHead h) { return h == KslHead::Mlp ? "mlp" : "conv"; }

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
  if (o.head == KslHead::Mlp) {
    fc1 = register_module("fc1", torch::nn::Linear(o.width, o.mlp_width));
    fc2 = register_module("fc2", torch::nn::Linear(o.mlp_width, o.length));
  } else {
    head1 = register_module("head1", torch::nn::Conv1d(torch::nn::Conv1dOptions(2 * o.width, o.mlp_width, 1)));
    head2 = register_module("head2", torch::nn::Conv1d(torch::nn::Conv1dOptions(o.mlp_width, 1, 1)));
  }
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

torch::Tensor KslNetImpl::forward(const torch::Tensor& features, const torch::Tensor& concepts,
                                  const torch::Tensor& lengths) {
  const bool conv_head = opt_.head == KslHead::Conv;
  TORCH_CHECK(features.dim() == 3 && features.size(2) == opt_.state_dim &&
                  (conv_head || features.size(1) == opt_.length),
              "KslNet: features must be [B, T, Q] with Q=", opt_.state_dim, conv_head ? "" : " and T=",
              conv_head ? 0 : opt_.length);
  TORCH_CHECK(concepts.dim() == 2 && concepts.size(1) == opt_.concept_dim, "KslNet: concepts must be [K, P]");
  TORCH_CHECK(!lengths.defined() || conv_head, "KslNet: per-trajectory lengths need the conv head");
  const int64_t B = features.size(0), K = concepts.size(0), T = features.size(1);
  torch::Tensor pos, valid;  // [B, 3, T], [B, 1, T] (bool)
  if (lengths.defined()) {
    TORCH_CHECK(lengths.dim() == 1 && lengths.size(0) == B, "KslNet: lengths must be [B]");
    auto t = torch::arange(T, features.options()).unsqueeze(0);                              // [1, T]
    auto span = (lengths.to(features.dtype()) - 1).clamp_min(1).unsqueeze(1);             // [B, 1]
    valid = t < lengths.to(features.dtype()).unsqueeze(1);                                  // [B, T]
    auto u = t / span;
    // Zero past the end, like the features: exactly a trajectory of its own length.
    pos = torch::stack({u, torch::sin(M_PI * u), torch::cos(M_PI * u)}, 1) * valid.unsqueeze(1);
    valid = valid.unsqueeze(1);
  } else {
    auto base = T == opt_.length ? position_
                                 : [&] {
                                     auto u = T > 1 ? torch::linspace(0.0, 1.0, T, features.options())
                                                    : torch::zeros({1}, features.options());
                                     return torch::stack({u, torch::sin(M_PI * u), torch::cos(M_PI * u)});
                                   }();
    pos = base.unsqueeze(0).expand({B, kPositionChannels, T});
  }
  auto x = torch::cat({features.transpose(1, 2), pos}, 1);
  auto hs = state_conv->forward(x);             // [B, W, T], once per trajectory
  auto he = concept_proj->forward(concepts);    // [K, W], once per concept
  auto h = torch::relu(hs.unsqueeze(1) + he.unsqueeze(0).unsqueeze(-1));  // [B, K, W, T]
  h = h.reshape({B * K, opt_.width, T});
  // Past a trajectory's end every layer's output is zeroed, so the next
  // layer sees there what its own zero padding would give: the result for a
  // trajectory is the same whatever it was padded to. ReLU output is >= 0,
  // so zeroed steps never win the max-pool either.
  torch::Tensor vk;  // [B*K, 1, T]
  if (valid.defined()) {
    vk = valid.unsqueeze(1).expand({B, K, 1, T}).reshape({B * K, 1, T});
    h = h * vk;
  }
  for (const auto& m : *convs) {
    h = torch::relu(m->as<torch::nn::Conv1d>()->forward(h));
    if (vk.defined()) h = h * vk;
  }
  if (!conv_head) {
    auto pooled = std::get<0>(h.max(/*dim=*/2));  // [B*K, W]
    auto z = drop->forward(torch::relu(fc1->forward(drop->forward(pooled))));
    return fc2->forward(z).view({B, K, T});
  }
  auto pooled = std::get<0>(h.max(/*dim=*/2, /*keepdim=*/true)).expand({B * K, opt_.width, T});
  auto z = drop->forward(torch::relu(head1->forward(drop->forward(torch::cat({h, pooled}, 1)))));
  auto logits = head2->forward(z);  // [B*K, 1, T]
  if (vk.defined()) logits = logits.masked_fill(vk.logical_not(), -1e9);
  return logits.view({B, K, T});
}

int64_t KslNetImpl::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : parameters()) n += p.numel();
  return n;
}

}  // namespace ig::ground
