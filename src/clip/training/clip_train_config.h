#pragma once
// What `infoground clip train` trains and how (docs/clip.md, "Training"):
// the small CLIP's architecture, the frames it sees and the optimiser's
// schedule. Everything here is recorded with the checkpoints, so a resumed
// run refuses a changed setting.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>


namespace ig::clip {

struct ClipTrainConfig {
  // Image tower: a ViT over patch x patch patches of image_size px frames.
  int64_t image_size = 64, patch = 8, vision_width = 128, vision_layers = 4, vision_heads = 4;
  // Text tower: OpenAI's BPE vocabulary, context 77.
  int64_t text_width = 128, text_layers = 3, text_heads = 4, embed_dim = 128;
  int64_t context = 77, vocab_size = 49408;
  // Data: every `every`-th frame of each episode (and the last), from `camera`.
  std::string camera = "workspace_camera";
  int64_t every = 1;
  // Optimisation: AdamW (decay on matrices only), linear warm-up then cosine to 0.
  int64_t epochs = 4, batch = 128, warmup = 50;
  double lr = 5e-4, weight_decay = 0.1, beta1 = 0.9, beta2 = 0.98, eps = 1e-6;
  uint64_t seed = 0;
};

// ig::Error naming the option (--image-size, --patch, ...) for values the
// towers or the schedule cannot take. (No LibTorch here: the CLI checks
// options with it; clip_trainer.h turns the configuration into a model.)
void validate(const ClipTrainConfig& c);
nlohmann::json to_json(const ClipTrainConfig& c);

}  // namespace ig::clip
