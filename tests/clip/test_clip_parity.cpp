// encode_text / encode_image / logits against OpenAI's clip/model.py outputs
// (expected.json) within the fixture README's tolerance,
// |a - b| <= 1e-5 + 1e-4 |b| elementwise. Why this bound: re-running the
// reference in float64 moves values by at most 3.6e-6 (< 1e-5, the
// absolute term, covering near-zero entries) and by < 9e-7 relative to each
// tensor's largest value; batch composition alone moves them by 5e-7. A
// wrong layer (missing QuickGELU, LayerNorm eps, scaling, pooling index,
// a transposed projection) shifts outputs by 1e-2 or more.
#include <gtest/gtest.h>

#include <filesystem>

#include "clip/weights/clip_loader.h"
#include "clip/weights/safetensors_file.h"
#include "core/error.h"
#include "fixtures.h"

namespace ig::clip {
namespace {

using testing::check_close;
using testing::expected;
using testing::fixture;
using testing::tensor_from_json;

torch::Tensor image_input(const std::string& name) { return read_safetensors(fixture("image_inputs.safetensors")).tensors.at(name); }

void check_model(LoadedClip& clip, const std::string& model_name, int64_t R) {
  torch::InferenceMode guard;
  const auto& e = expected()["models"][model_name];
  const torch::Tensor tokens = testing::expected_tokens();
  EXPECT_EQ(check_close(clip.model->encode_text(tokens), tensor_from_json(e["encode_text"])), "") << "encode_text";
  const torch::Tensor prep = image_input("preprocessed_" + std::to_string(R));
  const torch::Tensor raw = image_input("raw_" + std::to_string(R));
  EXPECT_EQ(check_close(clip.model->encode_image(prep), tensor_from_json(e["encode_image_preprocessed"])), "");
  EXPECT_EQ(check_close(clip.model->encode_image(raw), tensor_from_json(e["encode_image_raw"])), "");
  EXPECT_EQ(check_close(clip.model->logits_per_image(prep, tokens), tensor_from_json(e["logits_per_image_preprocessed"])), "");
  EXPECT_EQ(check_close(clip.model->logits_per_image(raw, tokens), tensor_from_json(e["logits_per_image_raw"])), "");
  EXPECT_NEAR(clip.model->logit_scale.exp().item<double>(), e["logit_scale_exp"].get<double>(), 1e-6);
}

TEST(ClipParity, TinyVitSafetensors) {
  auto clip = load_clip(fixture("tiny_vit.safetensors"));
  EXPECT_EQ(clip.format, "safetensors");
  EXPECT_TRUE(clip.model->cfg.vit);
  EXPECT_EQ(clip.model->cfg.transformer_heads, 2);
  EXPECT_EQ(clip.model->cfg.vision_heads, 1);
  EXPECT_EQ(clip.model->cfg.image_resolution, 32);
  check_model(clip, "tiny_vit", 32);
}

TEST(ClipParity, TinyVitTorchScriptArchiveWithoutRunningIt) {
  auto clip = load_clip(fixture("tiny_vit.jit.pt"));
  EXPECT_EQ(clip.format, "torchscript");
  check_model(clip, "tiny_vit", 32);
}

TEST(ClipParity, TinyResNetSafetensors) {
  auto clip = load_clip(fixture("tiny_rn.safetensors"));
  EXPECT_FALSE(clip.model->cfg.vit);
  EXPECT_EQ(clip.model->cfg.vision_layers, (std::vector<int64_t>{1, 1, 1, 1}));
  EXPECT_EQ(clip.model->cfg.vision_heads, 4);
  check_model(clip, "tiny_rn", 64);
}

TEST(ClipParity, StateDictNamesAreOpenAIs) {
  // Our module tree has exactly the reference's state_dict names and shapes.
  for (const char* m : {"tiny_vit", "tiny_rn"}) {
    auto clip = load_clip(fixture(std::string(m) + ".safetensors"));
    std::map<std::string, std::vector<int64_t>> ours;
    for (const auto& p : clip.model->named_parameters(true)) ours[p.key()] = p.value().sizes().vec();
    for (const auto& b : clip.model->named_buffers(true)) ours[b.key()] = b.value().sizes().vec();
    const auto& e = expected()["models"][m];
    const auto names = e["state_dict_names"].get<std::vector<std::string>>();
    EXPECT_EQ(ours.size(), names.size()) << m;
    for (size_t i = 0; i < names.size(); ++i) {
      ASSERT_TRUE(ours.count(names[i])) << m << ": " << names[i];
      EXPECT_EQ(ours[names[i]], e["state_dict_shapes"][names[i]].get<std::vector<int64_t>>()) << names[i];
    }
  }
}

}  // namespace
}  // namespace ig::clip
