#pragma once
// KSL-Net, the key-state localisation network (paper Fig. 2, method.md §2).
//
//   per-step features s_t (Q) ─┐
//   position channels (3)  ────┼─▶ 1-D conv encoder ─▶ max-pool over time ─▶ MLP ─▶ T logits
//   concept embedding e_k (P) ─┘   (fully convolutional)                          softmax → p_k
//
// The paper appends e_k to every step, giving a (Q+P)×T input. The first
// convolution is linear, so its e_k part is the same at every step: we
// compute it once per concept (a per-concept bias, W_e·e_k summed over the
// kernel taps) and add it to the convolution of the per-step features,
// which are convolved once per trajectory instead of once per (trajectory,
// concept). This equals convolving the concatenated input when e_k is also
// present in the zero-padded border steps, and saves a factor ~K·(Q+P)/Q of
// first-layer work when P is a 512-d text embedding.
//
// Position information: three channels, u = t/(T-1), sin(πu), cos(πu); the
// max-pool discards where a feature fired, so the encoder needs to know
// "when" explicitly for the MLP to place the key state.
//
// Two output heads (KslHead):
//   Mlp   the paper's: max-pool over time, MLP, T logits. The output size
//         fixes T, so every trajectory must first be resampled to one length.
//   Conv  per-step logits: at every step the conv features, concatenated with
//         their max-pool over the trajectory (global context, as in a
//         segmentation network), go through a two-layer 1x1-conv MLP to one
//         logit. Nothing depends on T, so trajectories keep their own length:
//         a batch is zero-padded to its longest, `lengths` says where each
//         ends, steps past the end get logit -1e9 (p = 0) and are left out of
//         the max-pool, and u = t/(L_i-1) uses each trajectory's own length.
#include <torch/torch.h>

#include <string>

namespace ig::ground {

enum class KslHead { Mlp, Conv };

struct KslNetOptions {
  int64_t state_dim = 0;    // Q: per-step feature width
  int64_t concept_dim = 0;  // P: concept embedding width
  int64_t length = 0;       // T: normalised trajectory length (the MLP outputs T logits)
  int64_t width = 64;       // conv channels
  int64_t conv_layers = 3;  // number of conv layers (>= 1)
  int64_t kernel = 5;       // odd kernel size
  int64_t mlp_width = 128;  // hidden width of the output MLP
  double dropout = 0.3;     // paper A.5
  KslHead head = KslHead::Mlp;
};

// "mlp" | "conv"; anything else -> ig::Error naming --head.
KslHead parse_ksl_head(const std::string& name);
std::string ksl_head_name(KslHead h);

class KslNetImpl : public torch::nn::Module {
 public:
  explicit KslNetImpl(const KslNetOptions& o);
  // features [B, T, Q], concepts [K, P] -> logits [B, K, T]. `lengths`
  // (Conv head only; int64 [B], each in [1, T]): trajectory b occupies steps
  // [0, lengths[b]) and its features past that must be 0. Undefined: all T.
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& concepts,
                        const torch::Tensor& lengths = {});
  const KslNetOptions& options() const { return opt_; }
  int64_t parameter_count() const;

  static constexpr int64_t kPositionChannels = 3;

 private:
  KslNetOptions opt_;
  torch::nn::Conv1d state_conv{nullptr};     // (Q + 3) -> width, first layer, per-step part
  torch::nn::Linear concept_proj{nullptr};   // P -> width, first layer, e_k part (no bias)
  torch::nn::ModuleList convs{nullptr};      // width -> width, layers 2..L
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};    // Mlp head
  torch::nn::Conv1d head1{nullptr}, head2{nullptr};  // Conv head: 2*width -> mlp_width -> 1
  torch::nn::Dropout drop{nullptr};
  torch::Tensor position_;  // [3, T] buffer
};
TORCH_MODULE(KslNet);

}  // namespace ig::ground
