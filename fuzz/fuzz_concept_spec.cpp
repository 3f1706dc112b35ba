// Concept specs (JSON) into read_concept_spec.
#include "concepts/concept_spec.h"
#include "core/error.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = ig::fuzz::shm_path("spec") + ".json";
  ig::fuzz::write_bytes(path, data, size);
  try {
    ig::read_concept_spec(path);
  } catch (const ig::Error&) {
  }
  return 0;
}
