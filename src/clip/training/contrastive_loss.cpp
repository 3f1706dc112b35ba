#include "clip/training/contrastive_loss.h"

namespace ig::clip {

torch::Tensor clip_contrastive_loss(const torch::Tensor& image_features, const torch::Tensor& text_features,
                                    const torch::Tensor& logit_scale) {
  const torch::Tensor im = image_features / image_features.norm(2, 1, true);
  const torch::Tensor tx = text_features / text_features.norm(2, 1, true);
  const torch::Tensor logits = logit_scale.exp() * torch::matmul(im, tx.t());
  const torch::Tensor labels = torch::arange(logits.size(0), torch::kInt64);
  return 0.5 * (torch::nn::functional::cross_entropy(logits, labels) +
                torch::nn::functional::cross_entropy(logits.t(), labels));
}

}  // namespace ig::clip
