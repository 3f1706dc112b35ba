#pragma once
// A trained model as an ordinary CLIP safetensors file: OpenAI's state_dict
// names, float32, and in __metadata__ what the shapes cannot tell
// (transformer_heads, vision_heads) plus the architecture spelled out (every
// value load_clip checks against the shapes), the camera the frames came
// from (the scorer renders from it) and how it was trained. Written to a
// temporary name and renamed.
#include <map>
#include <string>

#include "clip/model/clip_model.h"

namespace ig::clip {

std::map<std::string, std::string> architecture_metadata(const ClipConfig& c);
void export_clip_safetensors(const std::string& path, ClipModelImpl& model,
                             std::map<std::string, std::string> metadata);

}  // namespace ig::clip
