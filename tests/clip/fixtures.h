#pragma once
// Paths and expected values of ../shared/fixtures/clip (README.md there):
// outputs of OpenAI's reference code for two tiny CLIP models.
#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>

namespace ig::clip::testing {

inline std::string fixture(const std::string& name) { return std::string(IG_SHARED_DIR) + "/fixtures/clip/" + name; }
const nlohmann::json& expected();  // expected.json, parsed once
// A JSON array of arrays of numbers -> float32 tensor (exact float32
// values written as doubles: parse as double, cast to float).
torch::Tensor tensor_from_json(const nlohmann::json& j);
// All 12 texts' token rows [12, 77] int64 from expected.json.
torch::Tensor expected_tokens();
// vocab.json + merges.txt as transformers' CLIPTokenizer stores them
// ("#version" header, one merge per line), written from the fixture's
// OpenAI vocabulary file (read here with zlib, independently of the tokenizer
// except for the id order, which vocab.json takes from an OpenAI tokenizer).
void write_hf_tokenizer_files(const std::string& dir);
// The fixture README's tolerance: |a - b| <= 1e-5 + 1e-4 |b| elementwise.
// Returns "" if within, else a description of the worst element.
std::string check_close(const torch::Tensor& a, const torch::Tensor& b);

}  // namespace ig::clip::testing
