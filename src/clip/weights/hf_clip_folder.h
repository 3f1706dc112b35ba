#pragma once
// Hugging Face CLIP checkpoints (transformers' CLIPModel saved with
// save_pretrained): a folder with config.json, model.safetensors,
// vocab.json and merges.txt. Their tensor names differ from OpenAI's; this
// maps them back (the inverse of transformers'
// convert_clip_original_pytorch_to_hf.py): q/k/v projections are
// concatenated into in_proj, layer_norm1/2 -> ln_1/2, fc1/fc2 -> c_fc/c_proj,
// pre_layrnorm (sic) -> ln_pre, and the two projection Linear weights are
// transposed into OpenAI's [width, embed] matrices.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "clip/model/clip_config.h"

namespace ig::clip {

bool is_hf_clip_folder(const std::string& dir);

// HF names -> OpenAI names; unknown or incomplete names are an ig::Error
// naming the tensor. `where` names the file in errors.
StateDict hf_to_openai(const StateDict& hf, const std::string& where);

// config.json -> overrides for infer_config (head counts, activation,
// layer-norm epsilon).
std::map<std::string, std::string> hf_config_overrides(const nlohmann::json& config, const std::string& where);

}  // namespace ig::clip
