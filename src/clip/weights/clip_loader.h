#pragma once
// One entry point for every CLIP checkpoint a user may have:
//   *.safetensors with OpenAI state_dict names (heads from __metadata__),
//   OpenAI's TorchScript archives (ViT-B-32.pt, ...; never executed),
//   a Hugging Face CLIP folder (config.json + model.safetensors +
//   vocab.json + merges.txt).
// The architecture is inferred from the shapes (clip_config.h); the model
// comes back in eval mode, float32 on the CPU, with the tokenizer that goes
// with it.
#include <string>

#include "clip/text/bpe_tokenizer.h"
#include "clip/model/clip_model.h"

namespace ig::clip {

struct LoadedClip {
  ClipModel model{nullptr};
  BpeTokenizer tokenizer;
  std::string format;       // "safetensors", "torchscript", "huggingface"
  std::string weights_id;   // content hash of the weights file (cache key)
  // The file's own key/value strings (safetensors __metadata__, the
  // archive's clip_config.json, config.json's overrides), e.g. the
  // "camera" a model trained by `clip train` saw.
  std::map<std::string, std::string> metadata;
};

// Where the OpenAI vocabulary is looked for when the checkpoint has none
// (safetensors, TorchScript): `vocab` if given, else
// bpe_simple_vocab_16e6.txt.gz next to the weights, else
// $INFOGROUND_CLIP_VOCAB, else the copy bundled in models/clip/ (the same
// file OpenAI's package ships; core/paths.h finds it). Not found: ig::Error
// saying so.
std::string find_openai_vocab(const std::string& weights_path, const std::string& vocab = "");

// Just the state dict (OpenAI names, native dtypes) and the overrides the
// file carries.
StateDict read_clip_state_dict(const std::string& path, std::map<std::string, std::string>& overrides,
                               std::string& format);

LoadedClip load_clip(const std::string& path, const std::string& vocab = "");

// A fast content fingerprint: FNV-1a over the size and 64 KiB samples at
// evenly spaced offsets (the first and last included). Different weights
// files differ within them in practice; reading all of a 350 MB checkpoint
// on every run just to key a cache is not worth it.
std::string file_fingerprint(const std::string& path);

}  // namespace ig::clip
