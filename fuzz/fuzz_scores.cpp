// Scores files (HDF5) into read_scores.
#include "core/error.h"
#include "fuzz_input_file.h"
#include "vlm/scores_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = ig::fuzz::shm_path("scores") + ".h5";
  ig::fuzz::write_bytes(path, data, size);
  try {
    ig::read_scores(path);
  } catch (const ig::Error&) {
  }
  return 0;
}
