#include "clip/weights/hf_clip_folder.h"

#include <filesystem>

#include "core/error.h"

namespace ig::clip {

namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

// "text_model.encoder.layers.3.rest" -> (3, "rest") if it has the prefix.
bool split_layer(const std::string& name, const std::string& prefix, std::string& index, std::string& rest) {
  if (!starts_with(name, prefix)) return false;
  const size_t dot = name.find('.', prefix.size());
  if (dot == std::string::npos) return false;
  index = name.substr(prefix.size(), dot - prefix.size());
  rest = name.substr(dot + 1);
  return true;
}

const std::map<std::string, std::string>& direct_names() {
  static const std::map<std::string, std::string> m = {
      {"text_model.embeddings.token_embedding.weight", "token_embedding.weight"},
      {"text_model.embeddings.position_embedding.weight", "positional_embedding"},
      {"text_model.final_layer_norm.weight", "ln_final.weight"},
      {"text_model.final_layer_norm.bias", "ln_final.bias"},
      {"vision_model.embeddings.class_embedding", "visual.class_embedding"},
      {"vision_model.embeddings.patch_embedding.weight", "visual.conv1.weight"},
      {"vision_model.embeddings.position_embedding.weight", "visual.positional_embedding"},
      {"vision_model.pre_layrnorm.weight", "visual.ln_pre.weight"},
      {"vision_model.pre_layrnorm.bias", "visual.ln_pre.bias"},
      {"vision_model.post_layernorm.weight", "visual.ln_post.weight"},
      {"vision_model.post_layernorm.bias", "visual.ln_post.bias"},
      {"logit_scale", "logit_scale"},
  };
  return m;
}

const std::map<std::string, std::string>& layer_names() {
  static const std::map<std::string, std::string> m = {
      {"self_attn.out_proj.weight", "attn.out_proj.weight"}, {"self_attn.out_proj.bias", "attn.out_proj.bias"},
      {"layer_norm1.weight", "ln_1.weight"},                 {"layer_norm1.bias", "ln_1.bias"},
      {"layer_norm2.weight", "ln_2.weight"},                 {"layer_norm2.bias", "ln_2.bias"},
      {"mlp.fc1.weight", "mlp.c_fc.weight"},                 {"mlp.fc1.bias", "mlp.c_fc.bias"},
      {"mlp.fc2.weight", "mlp.c_proj.weight"},               {"mlp.fc2.bias", "mlp.c_proj.bias"},
  };
  return m;
}

}  // namespace

bool is_hf_clip_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  return fs::is_directory(dir) && fs::exists(fs::path(dir) / "config.json");
}

StateDict hf_to_openai(const StateDict& hf, const std::string& where) {
  StateDict out;
  // (OpenAI layer prefix, "weight"|"bias") -> {q, k, v}
  std::map<std::pair<std::string, std::string>, std::map<char, torch::Tensor>> qkv;
  for (const auto& [name, t] : hf) {
    if (name == "text_model.embeddings.position_ids" || name == "vision_model.embeddings.position_ids") continue;
    if (name == "text_projection.weight") {
      out["text_projection"] = t.t().contiguous();
      continue;
    }
    if (name == "visual_projection.weight") {
      out["visual.proj"] = t.t().contiguous();
      continue;
    }
    if (auto it = direct_names().find(name); it != direct_names().end()) {
      out[it->second] = t;
      continue;
    }
    std::string index, rest, prefix;
    if (split_layer(name, "text_model.encoder.layers.", index, rest)) prefix = "transformer.resblocks." + index + ".";
    else if (split_layer(name, "vision_model.encoder.layers.", index, rest))
      prefix = "visual.transformer.resblocks." + index + ".";
    else fail(where, name, "unexpected tensor for a Hugging Face CLIP model");
    if (auto it = layer_names().find(rest); it != layer_names().end()) {
      out[prefix + it->second] = t;
      continue;
    }
    // self_attn.{q,k,v}_proj.{weight,bias}
    if (starts_with(rest, "self_attn.") && rest.size() > 17 && rest.compare(11, 6, "_proj.") == 0 &&
        (rest[10] == 'q' || rest[10] == 'k' || rest[10] == 'v')) {
      const std::string kind = rest.substr(17);
      if (kind == "weight" || kind == "bias") {
        qkv[{prefix, kind}][rest[10]] = t;
        continue;
      }
    }
    fail(where, name, "unexpected tensor for a Hugging Face CLIP model");
  }
  for (auto& [key, parts] : qkv) {
    const auto& [prefix, kind] = key;
    for (char c : {'q', 'k', 'v'})
      if (!parts.count(c)) {
        std::string hf_prefix = starts_with(prefix, "visual.") ? "vision_model.encoder.layers." : "text_model.encoder.layers.";
        std::string idx = prefix.substr(prefix.rfind('.', prefix.size() - 2) + 1);
        fail(where, hf_prefix + idx + "self_attn." + std::string(1, c) + "_proj." + kind, "missing tensor");
      }
    out[prefix + "attn.in_proj_" + kind] = torch::cat({parts['q'], parts['k'], parts['v']}, 0);
  }
  return out;
}

std::map<std::string, std::string> hf_config_overrides(const nlohmann::json& config, const std::string& where) {
  std::map<std::string, std::string> o;
  auto section = [&](const char* key) -> const nlohmann::json& {
    if (!config.contains(key) || !config[key].is_object()) fail(where, key, "missing object");
    return config[key];
  };
  const auto& text = section("text_config");
  const auto& vision = section("vision_config");
  auto int_field = [&](const nlohmann::json& s, const char* sec, const char* key) {
    if (!s.contains(key) || !s[key].is_number_integer()) fail(where, std::string(sec) + "." + key, "missing integer");
    return std::to_string(s[key].get<int64_t>());
  };
  o["transformer_heads"] = int_field(text, "text_config", "num_attention_heads");
  o["vision_heads"] = int_field(vision, "vision_config", "num_attention_heads");
  // transformers' defaults when the key is absent: quick_gelu, 1e-5.
  const std::string act_t = text.value("hidden_act", "quick_gelu"), act_v = vision.value("hidden_act", "quick_gelu");
  if (act_t != act_v) fail(where, "vision_config.hidden_act", "differs from text_config.hidden_act (" + act_t + ")");
  o["activation"] = act_t;
  const double eps_t = text.value("layer_norm_eps", 1e-5), eps_v = vision.value("layer_norm_eps", 1e-5);
  if (eps_t != eps_v) fail(where, "vision_config.layer_norm_eps", "differs from text_config.layer_norm_eps");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", eps_t);
  o["layer_norm_eps"] = buf;
  return o;
}

}  // namespace ig::clip
