#pragma once
// CLIP hyperparameters, inferred from a state dict's shapes exactly as
// OpenAI's clip/model.py build_model() does, so every official ViT (B/32,
// B/16, L/14, L/14@336) and ResNet (RN50, RN101, RN50x4, ...) loads. Head
// counts cannot be seen in shapes: build_model assumes width // 64, which
// the official checkpoints follow but small test models do not, so a file
// may override them (safetensors __metadata__, the TorchScript archive's
// extra/clip_config.json, a Hugging Face config.json).
#include <torch/torch.h>

#include <map>
#include <string>
#include <vector>

namespace ig::clip {

using StateDict = std::map<std::string, torch::Tensor>;

enum class Activation { kQuickGelu, kGelu };

struct ClipConfig {
  bool vit = true;                  // ViT vision tower, else ModifiedResNet
  int64_t embed_dim = 0;
  int64_t image_resolution = 0;
  std::vector<int64_t> vision_layers;  // ViT: {layers}; ResNet: blocks per stage (4)
  int64_t vision_width = 0;
  int64_t vision_patch_size = 0;       // ViT only
  int64_t vision_heads = 0;
  int64_t context_length = 0;
  int64_t vocab_size = 0;
  int64_t transformer_width = 0;
  int64_t transformer_heads = 0;
  int64_t transformer_layers = 0;
  Activation activation = Activation::kQuickGelu;  // OpenAI: QuickGELU; some HF conversions: GELU
  double layer_norm_eps = 1e-5;

  std::string describe() const;  // one line, e.g. "ViT-32 embed 512, vision 768x12 ..."
};

// Overrides: string values keyed like OpenAI's CLIP() arguments
// ("transformer_heads", "vision_heads"; others are checked against the
// shapes). `where` names the file in errors.
ClipConfig infer_config(const StateDict& sd, const std::map<std::string, std::string>& overrides,
                        const std::string& where);

}  // namespace ig::clip
