#pragma once
// CLIP's training objective: the symmetric InfoNCE loss over a batch of B
// matching (image, text) pairs, logits = exp(logit_scale) * cos(image_i,
// text_j), cross-entropy towards the diagonal, image->text and
// text->image averaged.
#include <torch/torch.h>

namespace ig::clip {

// image_features, text_features [B, D] (unnormalised); logit_scale a scalar (log).
torch::Tensor clip_contrastive_loss(const torch::Tensor& image_features, const torch::Tensor& text_features,
                                    const torch::Tensor& logit_scale);

}  // namespace ig::clip
