#pragma once
// safetensors files (https://github.com/huggingface/safetensors): an 8-byte
// little-endian header length, a JSON header {name: {dtype, shape,
// data_offsets}, "__metadata__": {str: str}}, then raw little-endian data.
// Read whole into tensors that own their memory; every offset and size is
// checked against the file so a truncated or corrupt file is an ig::Error
// naming the tensor, never a crash.
#include <torch/torch.h>

#include <map>
#include <string>
#include <vector>

namespace ig::clip {

struct SafetensorsFile {
  std::vector<std::string> names;               // sorted by name
  std::map<std::string, torch::Tensor> tensors;  // native dtype (F32, F16, BF16, I64, I32, U8, ...)
  std::map<std::string, std::string> metadata;   // __metadata__ (empty if absent)
};

SafetensorsFile read_safetensors(const std::string& path);

// Writes contiguous CPU tensors (F32, F16, BF16, I64, I32, U8) atomically,
// names in the given order, data 8-byte aligned. Used by tests (HF-layout
// folders, broken files) and by the embedding cache.
void write_safetensors(const std::string& path, const std::vector<std::pair<std::string, torch::Tensor>>& tensors,
                       const std::map<std::string, std::string>& metadata = {});

}  // namespace ig::clip
