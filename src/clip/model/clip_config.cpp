#include "clip/model/clip_config.h"

#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"

namespace ig::clip {

namespace {

const torch::Tensor& need(const StateDict& sd, const std::string& name, int64_t ndim, const std::string& where) {
  auto it = sd.find(name);
  if (it == sd.end()) fail(where, name, "missing tensor (needed to infer the architecture)");
  if (it->second.dim() != ndim)
    fail(where, name, "expected a " + std::to_string(ndim) + "-d tensor, got shape " + c10::str(it->second.sizes()));
  return it->second;
}

bool starts_with(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }
bool ends_with(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}

// Number of distinct values of the dot-separated field `field` among names
// starting with `prefix` (build_model's way of counting layers).
int64_t count_distinct(const StateDict& sd, const std::string& prefix, int field) {
  std::set<std::string> seen;
  for (const auto& [k, v] : sd) {
    if (!starts_with(k, prefix)) continue;
    std::stringstream ss(k);
    std::string part;
    for (int i = 0; i <= field && std::getline(ss, part, '.'); ++i)
      if (i == field) seen.insert(part);
  }
  return static_cast<int64_t>(seen.size());
}

int64_t round_sqrt(int64_t n) { return static_cast<int64_t>(std::llround(std::sqrt(static_cast<double>(n)))); }

int64_t parse_int(const std::string& v, const std::string& key, const std::string& where) {
  try {
    size_t used = 0;
    const long long x = std::stoll(v, &used);
    if (used != v.size()) throw std::invalid_argument(v);
    return x;
  } catch (const std::exception&) {
    fail(where, key, "expected an integer, got \"" + v + "\"");
  }
}

}  // namespace

std::string ClipConfig::describe() const {
  std::ostringstream o;
  o << (vit ? "ViT" : "ModifiedResNet") << " image " << image_resolution << ", embed " << embed_dim << ", vision width "
    << vision_width << " layers ";
  for (size_t i = 0; i < vision_layers.size(); ++i) o << (i ? "," : "") << vision_layers[i];
  if (vit) o << " patch " << vision_patch_size;
  o << " heads " << vision_heads << "; text width " << transformer_width << " layers " << transformer_layers << " heads "
    << transformer_heads << ", context " << context_length << ", vocab " << vocab_size;
  return o.str();
}

ClipConfig infer_config(const StateDict& sd, const std::map<std::string, std::string>& overrides,
                        const std::string& where) {
  ClipConfig c;
  c.vit = sd.count("visual.proj") > 0;
  if (c.vit) {
    const auto& conv1 = need(sd, "visual.conv1.weight", 4, where);
    c.vision_width = conv1.size(0);
    int64_t layers = 0;
    for (const auto& [k, v] : sd)
      if (starts_with(k, "visual.") && ends_with(k, ".attn.in_proj_weight")) ++layers;
    c.vision_layers = {layers};
    c.vision_patch_size = conv1.size(-1);
    const int64_t grid = round_sqrt(need(sd, "visual.positional_embedding", 2, where).size(0) - 1);
    c.image_resolution = c.vision_patch_size * grid;
    c.vision_heads = c.vision_width / 64;
  } else {
    if (!sd.count("visual.layer1.0.conv1.weight"))
      fail(where, "visual.proj", "missing tensor: neither a ViT (visual.proj) nor a ResNet (visual.layer1.0.conv1.weight) "
                                 "vision tower; is this a CLIP checkpoint?");
    for (int b = 1; b <= 4; ++b) c.vision_layers.push_back(count_distinct(sd, "visual.layer" + std::to_string(b), 2));
    c.vision_width = need(sd, "visual.layer1.0.conv1.weight", 4, where).size(0);
    const int64_t out_w = round_sqrt(need(sd, "visual.attnpool.positional_embedding", 2, where).size(0) - 1);
    c.image_resolution = out_w * 32;
    c.vision_heads = c.vision_width * 32 / 64;
  }
  c.embed_dim = need(sd, "text_projection", 2, where).size(1);
  c.context_length = need(sd, "positional_embedding", 2, where).size(0);
  c.vocab_size = need(sd, "token_embedding.weight", 2, where).size(0);
  c.transformer_width = need(sd, "ln_final.weight", 1, where).size(0);
  c.transformer_heads = c.transformer_width / 64;
  c.transformer_layers = count_distinct(sd, "transformer.resblocks", 2);

  // Head counts come from the file when it says; every other value the
  // file states must agree with the shapes.
  for (const auto& [key, value] : overrides) {
    if (key == "transformer_heads") c.transformer_heads = parse_int(value, key, where);
    else if (key == "vision_heads") c.vision_heads = parse_int(value, key, where);
    else if (key == "activation") {
      if (value == "quick_gelu") c.activation = Activation::kQuickGelu;
      else if (value == "gelu") c.activation = Activation::kGelu;
      else fail(where, key, "expected quick_gelu or gelu, got \"" + value + "\"");
    } else if (key == "layer_norm_eps") c.layer_norm_eps = std::stod(value);
    else {
      int64_t inferred = -1;
      if (key == "embed_dim") inferred = c.embed_dim;
      else if (key == "image_resolution") inferred = c.image_resolution;
      else if (key == "vision_width") inferred = c.vision_width;
      else if (key == "vision_patch_size" && c.vit) inferred = c.vision_patch_size;
      else if (key == "context_length") inferred = c.context_length;
      else if (key == "vocab_size") inferred = c.vocab_size;
      else if (key == "transformer_width") inferred = c.transformer_width;
      else if (key == "transformer_layers") inferred = c.transformer_layers;
      else if (key == "vision_layers" && c.vit) inferred = c.vision_layers[0];
      if (inferred >= 0 && parse_int(value, key, where) != inferred)
        fail(where, key, "the file says " + value + " but the tensor shapes give " + std::to_string(inferred));
    }
  }
  if (c.transformer_heads <= 0 || c.transformer_width % c.transformer_heads != 0)
    fail(where, "transformer_heads",
         "cannot use " + std::to_string(c.transformer_heads) + " heads for text width " +
             std::to_string(c.transformer_width) + " (width // 64 rule fails; give transformer_heads in the metadata)");
  const int64_t attn_width = c.vit ? c.vision_width : c.vision_width * 32;
  if (c.vision_heads <= 0 || attn_width % c.vision_heads != 0)
    fail(where, "vision_heads", "cannot use " + std::to_string(c.vision_heads) + " heads for vision attention width " +
                                    std::to_string(attn_width) + " (give vision_heads in the metadata)");
  if (c.transformer_layers <= 0) fail(where, "transformer.resblocks.0.attn.in_proj_weight", "missing tensor");
  if (c.vit && c.vision_layers[0] <= 0) fail(where, "visual.transformer.resblocks.0.attn.in_proj_weight", "missing tensor");
  return c;
}

}  // namespace ig::clip
