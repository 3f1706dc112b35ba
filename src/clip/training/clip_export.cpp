#include "clip/training/clip_export.h"

#include "clip/weights/safetensors_file.h"

namespace ig::clip {

std::map<std::string, std::string> architecture_metadata(const ClipConfig& c) {
  auto s = [](int64_t v) { return std::to_string(v); };
  return {{"embed_dim", s(c.embed_dim)},
          {"image_resolution", s(c.image_resolution)},
          {"vision_layers", s(c.vision_layers.at(0))},
          {"vision_width", s(c.vision_width)},
          {"vision_patch_size", s(c.vision_patch_size)},
          {"vision_heads", s(c.vision_heads)},
          {"context_length", s(c.context_length)},
          {"vocab_size", s(c.vocab_size)},
          {"transformer_width", s(c.transformer_width)},
          {"transformer_heads", s(c.transformer_heads)},
          {"transformer_layers", s(c.transformer_layers)}};
}

void export_clip_safetensors(const std::string& path, ClipModelImpl& model,
                             std::map<std::string, std::string> metadata) {
  torch::NoGradGuard no_grad;
  for (const auto& [k, v] : architecture_metadata(model.cfg)) metadata[k] = v;
  std::vector<std::pair<std::string, torch::Tensor>> tensors;
  for (const auto& p : model.named_parameters(true)) tensors.emplace_back(p.key(), p.value().detach().contiguous());
  for (const auto& b : model.named_buffers(true)) tensors.emplace_back(b.key(), b.value().detach().contiguous());
  std::sort(tensors.begin(), tensors.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  write_safetensors(path, tensors, metadata);
}

}  // namespace ig::clip
