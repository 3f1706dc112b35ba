#include "clip/training/clip_train_config.h"

#include "clip/training/clip_trainer.h"
#include "core/error.h"

namespace ig::clip {

namespace {
void positive(int64_t v, const char* flag) {
  if (v < 1) fail(flag, "must be at least 1 (got " + std::to_string(v) + ")");
}
void divides(int64_t width, int64_t heads, const char* width_flag, const char* heads_flag) {
  if (width % heads != 0)
    fail(heads_flag, std::to_string(heads) + " heads do not divide " + width_flag + " " + std::to_string(width));
}
}  // namespace

void validate(const ClipTrainConfig& t) {
  positive(t.image_size, "--image-size");
  positive(t.patch, "--patch");
  if (t.image_size % t.patch != 0)
    fail("--image-size", std::to_string(t.image_size) + " px is not a multiple of the ViT patch size " +
                             std::to_string(t.patch) + " (the image tower cannot take it)");
  for (auto [v, f] : {std::pair{t.vision_width, "--vision-width"}, {t.vision_layers, "--vision-layers"},
                      {t.vision_heads, "--vision-heads"}, {t.text_width, "--text-width"},
                      {t.text_layers, "--text-layers"}, {t.text_heads, "--text-heads"}, {t.embed_dim, "--embed-dim"},
                      {t.epochs, "--epochs"}, {t.batch, "--batch"}, {t.every, "--every"}})
    positive(v, f);
  if (t.batch < 2) fail("--batch", "contrastive training needs at least 2 pairs per batch");
  if (t.warmup < 0) fail("--warmup", "must not be negative");
  if (!(t.lr > 0)) fail("--lr", "must be positive");
  divides(t.vision_width, t.vision_heads, "--vision-width", "--vision-heads");
  divides(t.text_width, t.text_heads, "--text-width", "--text-heads");
}

ClipConfig model_config(const ClipTrainConfig& t) {
  validate(t);
  ClipConfig c;
  c.vit = true;
  c.embed_dim = t.embed_dim;
  c.image_resolution = t.image_size;
  c.vision_layers = {t.vision_layers};
  c.vision_width = t.vision_width;
  c.vision_patch_size = t.patch;
  c.vision_heads = t.vision_heads;
  c.context_length = t.context;
  c.vocab_size = t.vocab_size;
  c.transformer_width = t.text_width;
  c.transformer_heads = t.text_heads;
  c.transformer_layers = t.text_layers;
  return c;
}

nlohmann::json to_json(const ClipTrainConfig& c) {
  return {{"image_size", c.image_size},   {"patch", c.patch},           {"vision_width", c.vision_width},
          {"vision_layers", c.vision_layers}, {"vision_heads", c.vision_heads}, {"text_width", c.text_width},
          {"text_layers", c.text_layers}, {"text_heads", c.text_heads}, {"embed_dim", c.embed_dim},
          {"context", c.context},         {"vocab_size", c.vocab_size}, {"camera", c.camera},
          {"every", c.every},             {"epochs", c.epochs},         {"batch", c.batch},
          {"warmup", c.warmup},           {"lr", c.lr},                 {"weight_decay", c.weight_decay},
          {"beta1", c.beta1},             {"beta2", c.beta2},           {"eps", c.eps},
          {"seed", c.seed}};
}

}  // namespace ig::clip
