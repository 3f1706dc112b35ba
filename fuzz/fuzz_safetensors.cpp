// Safetensors files (header JSON and data offsets) into read_safetensors.
#include "clip/weights/safetensors_file.h"
#include "core/error.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = ig::fuzz::shm_path("st") + ".safetensors";
  ig::fuzz::write_bytes(path, data, size);
  try {
    ig::clip::read_safetensors(path);
  } catch (const ig::Error&) {
  }
  return 0;
}
