#include "clip/weights/clip_loader.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "clip/weights/hf_clip_folder.h"
#include "clip/weights/safetensors_file.h"
#include "clip/weights/torchscript_archive.h"
#include "core/error.h"
#include "core/files/json_file.h"
#include "core/paths.h"

namespace ig::clip {

namespace fs = std::filesystem;

std::string find_openai_vocab(const std::string& weights_path, const std::string& vocab) {
  if (!vocab.empty()) {
    if (!fs::is_regular_file(vocab)) fail(vocab, "", "BPE vocabulary not found");
    return vocab;
  }
  const fs::path next_to = fs::path(weights_path).parent_path() / "bpe_simple_vocab_16e6.txt.gz";
  if (fs::is_regular_file(next_to)) return next_to.string();
  if (const char* env = std::getenv("INFOGROUND_CLIP_VOCAB"); env && *env) {
    if (!fs::is_regular_file(env)) fail(env, "INFOGROUND_CLIP_VOCAB", "BPE vocabulary not found");
    return env;
  }
  // OpenAI's package ships the vocabulary beside its code; so do we.
  const std::string bundled = data_path("models/clip/bpe_simple_vocab_16e6.txt.gz");
  if (fs::is_regular_file(bundled)) return bundled;
  fail(weights_path, "vocabulary",
       "no bpe_simple_vocab_16e6.txt.gz next to the weights nor bundled at " + bundled +
           "; pass --vocab or set INFOGROUND_CLIP_VOCAB");
}

StateDict read_clip_state_dict(const std::string& path, std::map<std::string, std::string>& overrides,
                               std::string& format) {
  if (!fs::exists(path)) fail(path, "", "weights not found");
  if (is_hf_clip_folder(path)) {
    format = "huggingface";
    const std::string cfg_path = (fs::path(path) / "config.json").string();
    const std::string st_path = (fs::path(path) / "model.safetensors").string();
    if (!fs::is_regular_file(st_path))
      fail(st_path, "", "missing (a Hugging Face CLIP folder needs model.safetensors; pytorch_model.bin is not read)");
    overrides = hf_config_overrides(read_json(cfg_path), cfg_path);
    auto st = read_safetensors(st_path);
    return hf_to_openai(StateDict(st.tensors.begin(), st.tensors.end()), st_path);
  }
  if (fs::is_directory(path)) fail(path, "config.json", "a directory of weights must be a Hugging Face CLIP folder");
  if (is_zip_file(path)) {
    format = "torchscript";
    auto a = read_torchscript_archive(path);
    overrides = a.config;
    return a.tensors;
  }
  format = "safetensors";
  auto st = read_safetensors(path);
  overrides = st.metadata;
  return StateDict(st.tensors.begin(), st.tensors.end());
}

LoadedClip load_clip(const std::string& path, const std::string& vocab) {
  std::map<std::string, std::string> overrides;
  std::string format;
  StateDict sd = read_clip_state_dict(path, overrides, format);
  const std::string where = format == "huggingface" ? (fs::path(path) / "model.safetensors").string() : path;
  ClipConfig cfg = infer_config(sd, overrides, where);
  LoadedClip out;
  out.model = ClipModel(cfg);
  out.model->load(sd, where);
  out.format = format;
  out.metadata = overrides;
  if (format == "huggingface") {
    out.tokenizer = BpeTokenizer::from_hf_files((fs::path(path) / "vocab.json").string(),
                                                (fs::path(path) / "merges.txt").string());
    out.weights_id = file_fingerprint(where);
  } else {
    out.tokenizer = BpeTokenizer::from_openai_vocab(find_openai_vocab(path, vocab));
    out.weights_id = file_fingerprint(path);
  }
  if (out.tokenizer.vocab_size() > cfg.vocab_size)
    fail(where, "token_embedding.weight", "has " + std::to_string(cfg.vocab_size) + " rows but the tokenizer has " +
                                              std::to_string(out.tokenizer.vocab_size()) + " ids");
  return out;
}

std::string file_fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(path, "", "cannot open");
  const uint64_t size = static_cast<uint64_t>(in.tellg());
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const char* p, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  };
  mix(reinterpret_cast<const char*>(&size), sizeof size);
  const uint64_t chunk = 1 << 16;
  const int samples = 16;
  std::vector<char> buf(chunk);
  for (int s = 0; s < samples; ++s) {
    const uint64_t off = size <= chunk ? 0 : (size - chunk) * s / (samples - 1);
    in.seekg(static_cast<std::streamoff>(off));
    in.read(buf.data(), static_cast<std::streamsize>(std::min(chunk, size)));
    mix(buf.data(), static_cast<size_t>(in.gcount()));
    in.clear();
    if (size <= chunk) break;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace ig::clip
