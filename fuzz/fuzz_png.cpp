// PNG input into read_png_rgb.
#include "clip/image/png_image.h"
#include "core/error.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = ig::fuzz::shm_path("png") + ".png";
  ig::fuzz::write_bytes(path, data, size);
  try {
    ig::clip::read_png_rgb(path);
  } catch (const ig::Error&) {
  }
  return 0;
}
