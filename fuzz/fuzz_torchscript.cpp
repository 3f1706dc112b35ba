// TorchScript archives (zip with data.pkl and tensor records) into
// read_torchscript_archive.
#include "clip/weights/torchscript_archive.h"
#include "core/error.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = ig::fuzz::shm_path("ts") + ".pt";
  ig::fuzz::write_bytes(path, data, size);
  try {
    ig::clip::read_torchscript_archive(path);
  } catch (const ig::Error&) {
  }
  return 0;
}
