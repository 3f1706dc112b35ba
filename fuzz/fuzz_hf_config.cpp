// Hugging Face CLIP config.json into hf_config_overrides.
#include <nlohmann/json.hpp>

#include "clip/weights/hf_clip_folder.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    ig::clip::hf_config_overrides(j, "config.json");
  } catch (const ig::Error&) {
  }
  return 0;
}
