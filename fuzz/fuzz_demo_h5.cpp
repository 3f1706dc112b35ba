// Demo files: HDF5 bytes (and the .json beside them) into DemoReader, then
// every episode read, frames included.
#include <fstream>

#include "core/error.h"
#include "data/demo_file.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string h5 = ig::fuzz::shm_path("demo") + ".h5", js = ig::fuzz::shm_path("demo") + ".json";
  const auto [h5_bytes, json_bytes] = ig::fuzz::split_two(data, size);
  std::ofstream(h5, std::ios::binary | std::ios::trunc) << h5_bytes;
  std::ofstream(js, std::ios::binary | std::ios::trunc) << json_bytes;
  try {
    const ig::DemoReader r(h5);
    for (int64_t i = 0; i < r.size() && i < 8; ++i) r.read(i, true);
  } catch (const ig::Error&) {
  }
  return 0;
}
