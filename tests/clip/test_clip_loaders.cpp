// The three checkpoint layouts and their failure modes: a Hugging Face
// folder written from the fixture's tensors under HF names gives the same
// outputs; truncated, incomplete, mis-shaped or foreign files are one clear
// error naming the tensor.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "clip/weights/clip_loader.h"
#include "clip/weights/safetensors_file.h"
#include "core/error.h"
#include "fixtures.h"
#include "../support/error_of.h"

namespace ig::clip {
namespace {

using ig::test::error_of;

namespace fs = std::filesystem;
using testing::check_close;
using testing::expected;
using testing::fixture;
using testing::tensor_from_json;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(IG_BINARY_DIR) / "test_clip_loaders" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// transformers' convert_clip_original_pytorch_to_hf.py, written out
// independently of the loader's inverse mapping.
std::vector<std::pair<std::string, torch::Tensor>> to_hf_names(const SafetensorsFile& st) {
  std::vector<std::pair<std::string, torch::Tensor>> out;
  auto rename_layer = [](const std::string& rest) -> std::string {
    static const std::map<std::string, std::string> m = {
        {"attn.out_proj.weight", "self_attn.out_proj.weight"}, {"attn.out_proj.bias", "self_attn.out_proj.bias"},
        {"ln_1.weight", "layer_norm1.weight"}, {"ln_1.bias", "layer_norm1.bias"}, {"ln_2.weight", "layer_norm2.weight"},
        {"ln_2.bias", "layer_norm2.bias"}, {"mlp.c_fc.weight", "mlp.fc1.weight"}, {"mlp.c_fc.bias", "mlp.fc1.bias"},
        {"mlp.c_proj.weight", "mlp.fc2.weight"}, {"mlp.c_proj.bias", "mlp.fc2.bias"}};
    return m.at(rest);
  };
  const std::map<std::string, std::string> direct = {
      {"token_embedding.weight", "text_model.embeddings.token_embedding.weight"},
      {"positional_embedding", "text_model.embeddings.position_embedding.weight"},
      {"ln_final.weight", "text_model.final_layer_norm.weight"},
      {"ln_final.bias", "text_model.final_layer_norm.bias"},
      {"visual.class_embedding", "vision_model.embeddings.class_embedding"},
      {"visual.conv1.weight", "vision_model.embeddings.patch_embedding.weight"},
      {"visual.positional_embedding", "vision_model.embeddings.position_embedding.weight"},
      {"visual.ln_pre.weight", "vision_model.pre_layrnorm.weight"},
      {"visual.ln_pre.bias", "vision_model.pre_layrnorm.bias"},
      {"visual.ln_post.weight", "vision_model.post_layernorm.weight"},
      {"visual.ln_post.bias", "vision_model.post_layernorm.bias"},
      {"logit_scale", "logit_scale"}};
  for (const auto& name : st.names) {
    const torch::Tensor& t = st.tensors.at(name);
    if (direct.count(name)) {
      out.push_back({direct.at(name), t});
    } else if (name == "text_projection") {
      out.push_back({"text_projection.weight", t.t().contiguous()});
    } else if (name == "visual.proj") {
      out.push_back({"visual_projection.weight", t.t().contiguous()});
    } else {
      const bool vis = name.rfind("visual.", 0) == 0;
      const std::string base = vis ? "visual.transformer.resblocks." : "transformer.resblocks.";
      const std::string tail = name.substr(base.size());
      const std::string idx = tail.substr(0, tail.find('.')), rest = tail.substr(tail.find('.') + 1);
      const std::string hf = std::string(vis ? "vision_model" : "text_model") + ".encoder.layers." + idx + ".";
      if (rest == "attn.in_proj_weight" || rest == "attn.in_proj_bias") {
        const std::string kind = rest == "attn.in_proj_weight" ? "weight" : "bias";
        auto parts = t.chunk(3, 0);
        out.push_back({hf + "self_attn.q_proj." + kind, parts[0].contiguous()});
        out.push_back({hf + "self_attn.k_proj." + kind, parts[1].contiguous()});
        out.push_back({hf + "self_attn.v_proj." + kind, parts[2].contiguous()});
      } else {
        out.push_back({hf + rename_layer(rest), t});
      }
    }
  }
  out.push_back({"text_model.embeddings.position_ids", torch::arange(77).unsqueeze(0)});
  return out;
}

void write_hf_folder(const fs::path& dir, const std::vector<std::pair<std::string, torch::Tensor>>& tensors) {
  write_safetensors((dir / "model.safetensors").string(), tensors, {{"format", "pt"}});
  nlohmann::json cfg = {
      {"architectures", {"CLIPModel"}},
      {"projection_dim", 32},
      {"text_config", {{"hidden_size", 32}, {"num_attention_heads", 2}, {"num_hidden_layers", 2}, {"hidden_act", "quick_gelu"}, {"layer_norm_eps", 1e-5}}},
      {"vision_config", {{"hidden_size", 64}, {"num_attention_heads", 1}, {"num_hidden_layers", 2}, {"patch_size", 8}, {"image_size", 32}, {"hidden_act", "quick_gelu"}, {"layer_norm_eps", 1e-5}}}};
  std::ofstream(dir / "config.json") << cfg.dump(2);
  testing::write_hf_tokenizer_files(dir.string());
}

TEST(ClipLoaders, HuggingFaceFolderMatchesOpenAIOutputs) {
  const fs::path dir = scratch("hf_tiny_vit");
  write_hf_folder(dir, to_hf_names(read_safetensors(fixture("tiny_vit.safetensors"))));
  auto clip = load_clip(dir.string());
  EXPECT_EQ(clip.format, "huggingface");
  torch::InferenceMode guard;
  const auto& e = expected()["models"]["tiny_vit"];
  const torch::Tensor tokens = testing::expected_tokens();
  for (const auto& t : expected()["texts"])
    EXPECT_EQ(clip.tokenizer.tokenize(t["text"]), t["token_ids"].get<std::vector<int64_t>>()) << t["text"];
  EXPECT_EQ(check_close(clip.model->encode_text(tokens), tensor_from_json(e["encode_text"])), "");
  const torch::Tensor prep = read_safetensors(fixture("image_inputs.safetensors")).tensors.at("preprocessed_32");
  EXPECT_EQ(check_close(clip.model->encode_image(prep), tensor_from_json(e["encode_image_preprocessed"])), "");
  EXPECT_EQ(check_close(clip.model->logits_per_image(prep, tokens), tensor_from_json(e["logits_per_image_preprocessed"])), "");
}

TEST(ClipLoaders, HuggingFaceFolderMissingProjectionIsNamed) {
  const fs::path dir = scratch("hf_missing");
  auto t = to_hf_names(read_safetensors(fixture("tiny_vit.safetensors")));
  t.erase(std::remove_if(t.begin(), t.end(), [](const auto& p) { return p.first == "text_model.encoder.layers.1.self_attn.k_proj.bias"; }), t.end());
  write_hf_folder(dir, t);
  const std::string err = error_of([&] { load_clip(dir.string()); });
  EXPECT_NE(err.find("text_model.encoder.layers.1.self_attn.k_proj.bias"), std::string::npos) << err;
}

TEST(ClipLoaders, Float16AndBFloat16WeightsLoad) {
  const auto st = read_safetensors(fixture("tiny_vit.safetensors"));
  for (auto dtype : {torch::kFloat16, torch::kBFloat16}) {
    const fs::path dir = scratch(dtype == torch::kFloat16 ? "fp16" : "bf16");
    std::vector<std::pair<std::string, torch::Tensor>> t;
    for (const auto& n : st.names) t.push_back({n, st.tensors.at(n).to(dtype)});
    write_safetensors((dir / "m.safetensors").string(), t, st.metadata);
    fs::copy_file(fixture("bpe_simple_vocab_16e6.txt.gz"), dir / "bpe_simple_vocab_16e6.txt.gz");
    auto clip = load_clip((dir / "m.safetensors").string());
    // Each weight is exactly the fp32 value of its rounded copy.
    for (const auto& p : clip.model->named_parameters())
      EXPECT_TRUE(torch::equal(p.value(), st.tensors.at(p.key()).to(dtype).to(torch::kFloat32))) << p.key();
  }
}

TEST(ClipLoaders, TruncatedSafetensorsNamesTheTensor) {
  const fs::path dir = scratch("truncated");
  const std::string path = (dir / "cut.safetensors").string();
  fs::copy_file(fixture("tiny_vit.safetensors"), path);
  fs::resize_file(path, fs::file_size(path) - 1000);
  const std::string err = error_of([&] { read_safetensors(path); });
  EXPECT_NE(err.find("truncated"), std::string::npos) << err;
  EXPECT_NE(err.find(path), std::string::npos) << err;
  fs::resize_file(path, 5);
  EXPECT_NE(error_of([&] { read_safetensors(path); }).find("too short"), std::string::npos);
}

// Header numbers that are not int64_t integers: a float past its range in
// data_offsets (the fuzzer's finding: undefined behaviour in nlohmann's
// conversion), a float shape, a shape whose product overflows, a dtype that
// is not a string. Each is one line naming the tensor's field.
TEST(ClipLoaders, SafetensorsHeaderNumbersMustBeIntegers) {
  const fs::path dir = scratch("st_ints");
  auto write = [&](const std::string& header) {
    const std::string path = (dir / "h.safetensors").string();
    std::ofstream f(path, std::ios::binary);
    uint64_t n = header.size();
    for (int i = 0; i < 8; ++i) f.put(static_cast<char>((n >> (8 * i)) & 0xff));
    f << header << std::string(32, '\0');
    return path;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"c": {"dtype": "I64", "shape": [3], "data_offsets": [0, 5.555555555555555e72]}})", "c.data_offsets"},
      {R"({"c": {"dtype": "I64", "shape": [3], "data_offsets": [0, 18446744073709551615]}})", "c.data_offsets"},
      {R"({"c": {"dtype": "F32", "shape": [2.5], "data_offsets": [0, 8]}})", "c.shape"},
      {R"({"c": {"dtype": "F32", "shape": [4294967296, 4294967296], "data_offsets": [0, 8]}})", "c.shape"},
      {R"({"c": {"dtype": 7, "shape": [2], "data_offsets": [0, 8]}})", "c.dtype"},
  };
  for (const auto& [header, field] : cases) {
    const std::string path = write(header);
    const std::string err = error_of([&] { read_safetensors(path); });
    EXPECT_NE(err.find(path + ": " + field), std::string::npos) << header << "\n" << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  }
}

TEST(ClipLoaders, MissingAndMisshapedTensorsAreNamed) {
  auto st = read_safetensors(fixture("tiny_vit.safetensors"));
  const fs::path dir = scratch("broken");
  fs::copy_file(fixture("bpe_simple_vocab_16e6.txt.gz"), dir / "bpe_simple_vocab_16e6.txt.gz");
  auto write_without = [&](const std::string& drop, const std::string& reshape) {
    std::vector<std::pair<std::string, torch::Tensor>> t;
    for (const auto& n : st.names) {
      if (n == drop) continue;
      t.push_back({n, n == reshape ? st.tensors.at(n).narrow(0, 0, st.tensors.at(n).size(0) - 1).contiguous() : st.tensors.at(n)});
    }
    const std::string p = (dir / "m.safetensors").string();
    write_safetensors(p, t, st.metadata);
    return p;
  };
  std::string err = error_of([&] { load_clip(write_without("transformer.resblocks.1.ln_2.weight", "")); });
  EXPECT_NE(err.find("transformer.resblocks.1.ln_2.weight: missing tensor"), std::string::npos) << err;
  err = error_of([&] { load_clip(write_without("", "visual.transformer.resblocks.0.mlp.c_fc.bias")); });
  EXPECT_NE(err.find("visual.transformer.resblocks.0.mlp.c_fc.bias: expected shape [256], got [255]"), std::string::npos) << err;
  err = error_of([&] { load_clip(write_without("visual.proj", "")); });  // no ViT head: taken for a ResNet, which it is not
  EXPECT_NE(err.find("visual.proj"), std::string::npos) << err;
}

TEST(ClipLoaders, HeadsRuleWithoutMetadataIsExplained) {
  // OpenAI's build_model divides by zero here (width 32 // 64 = 0).
  auto st = read_safetensors(fixture("tiny_vit.safetensors"));
  const fs::path dir = scratch("nometa");
  std::vector<std::pair<std::string, torch::Tensor>> t;
  for (const auto& n : st.names) t.push_back({n, st.tensors.at(n)});
  write_safetensors((dir / "m.safetensors").string(), t);
  fs::copy_file(fixture("bpe_simple_vocab_16e6.txt.gz"), dir / "bpe_simple_vocab_16e6.txt.gz");
  const std::string err = error_of([&] { load_clip((dir / "m.safetensors").string()); });
  EXPECT_NE(err.find("transformer_heads"), std::string::npos) << err;
}

TEST(ClipLoaders, ForeignFilesAreRejected) {
  EXPECT_NE(error_of([] { load_clip(fixture("expected.json")); }).find("expected.json"), std::string::npos);
  EXPECT_NE(error_of([] { load_clip(fixture("image_inputs.safetensors")); }).find("missing tensor"), std::string::npos);
  EXPECT_NE(error_of([] { load_clip(fixture("nope.pt")); }).find("not found"), std::string::npos);
  // A zip that is not a TorchScript archive.
  const fs::path dir = scratch("zip");
  {
    std::ofstream z(dir / "x.pt", std::ios::binary);
    z << "PK\x03\x04garbage";
  }
  EXPECT_NE(error_of([&] { load_clip((dir / "x.pt").string()); }).find("x.pt"), std::string::npos);
}

TEST(ClipLoaders, TruncatedTorchScriptArchiveIsAClearError) {
  const fs::path dir = scratch("jit_cut");
  const std::string path = (dir / "cut.pt").string();
  fs::copy_file(fixture("tiny_vit.jit.pt"), path);
  fs::resize_file(path, fs::file_size(path) / 2);
  const std::string err = error_of([&] { load_clip(path); });
  EXPECT_NE(err.find(path), std::string::npos) << err;
}

}  // namespace
}  // namespace ig::clip
