#pragma once
// A freshly built ClipModel's weights as OpenAI's CLIP.initialize_parameters
// sets them (token embedding N(0, 0.02), positional N(0, 0.01), attention
// in-projections N(0, W^-1/2), output projections N(0, W^-1/2 (2L)^-1/2),
// MLP inputs N(0, (2W)^-1/2), text projection N(0, W^-1/2), ViT class and
// positional embeddings and proj W^-1/2 N(0, 1), logit scale log(1/0.07)),
// applied to both towers' transformers; LayerNorms 1 / 0, attention biases
// 0, other biases and conv1 LibTorch's defaults. Draws from torch's global
// generator (seed it first). Leaves every parameter requiring gradients.
#include "clip/model/clip_model.h"

namespace ig::clip {

void initialize_for_training(ClipModelImpl& model);

}  // namespace ig::clip
