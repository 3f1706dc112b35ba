#pragma once
// OpenAI's official CLIP checkpoints (ViT-B-32.pt, RN50.pt, ...) are
// TorchScript zip archives. Their graphs hard-code CUDA devices and fp16, so
// we never load, compile or run them: we unpickle data.pkl (the module tree)
// with a resolver that turns every TorchScript class into a plain record of
// its attributes, collect the tensors by dotted attribute path (= the
// state_dict names) and map storages to the CPU. The code/ folder is never
// read. extra/clip_config.json, if present, supplies head counts.
#include <map>
#include <string>

#include "clip/model/clip_config.h"

namespace ig::clip {

struct ArchiveWeights {
  StateDict tensors;                            // native dtypes (fp16 in official archives)
  std::map<std::string, std::string> config;    // extra/clip_config.json, or empty
};

bool is_zip_file(const std::string& path);
ArchiveWeights read_torchscript_archive(const std::string& path);

}  // namespace ig::clip
