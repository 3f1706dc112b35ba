// Keys files (JSON) into read_keys.
#include "core/error.h"
#include "fuzz_input_file.h"
#include "ground/keys_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = ig::fuzz::shm_path("keys") + ".json";
  ig::fuzz::write_bytes(path, data, size);
  try {
    ig::read_keys(path);
  } catch (const ig::Error&) {
  }
  return 0;
}
