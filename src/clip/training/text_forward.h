#pragma once
// encode_text for training, on the shortest prefix that holds every row's
// end-of-text token: under CLIP's causal mask a position attends only to
// itself and earlier ones, so the pooled (end-of-text) output does not
// depend on the padding after it. Captions use ~30-60 of the 77
// positions, so this halves the text tower's cost; the result equals
// ClipModelImpl::encode_text up to float rounding (summation lengths
// differ), which the tests check.
#include <torch/torch.h>

#include "clip/model/clip_model.h"

namespace ig::clip {

torch::Tensor encode_text_trimmed(ClipModelImpl& model, const torch::Tensor& tokens);

}  // namespace ig::clip
