#pragma once
// Corrupts a file the way the fuzzer's hang did (docs/reliability.md,
// Fuzzing), or its allocation of 2^64 - 1 bytes: in its first global heap collection ("GCOL", where HDF5 keeps
// variable-length strings), the free-space object's size is set to 0, so
// libhdf5 1.10's walk of the collection would step by 0 for ever.
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace ig::test {

// kFreeSpaceSize: the hang's corruption; kCollectionSize: the
// collection's own size set to 2^64 - 1 (fuzz_scores, Run 7: libhdf5's
// end-of-allocation check wraps and it asks realloc for that size).
enum class HeapPart { kFreeSpaceSize, kCollectionSize };

// Returns the collection's byte offset, or -1 if the file has none (or no
// free-space object in it).
inline int64_t corrupt_global_heap(const std::string& path, HeapPart part = HeapPart::kFreeSpaceSize) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t at = bytes.find("GCOL");
  if (at == std::string::npos || at + 16 > bytes.size()) return -1;
  auto u64 = [&](size_t o) {
    uint64_t v = 0;
    for (int b = 7; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(bytes[o + b]);
    return v;
  };
  // Objects: index (2 bytes), references (2), reserved (4), size (8), data
  // padded to 8 bytes; the free space is index 0.
  const uint64_t end = at + u64(at + 8);
  size_t p = at + 16;
  while (p + 16 <= end && (bytes[p] != 0 || bytes[p + 1] != 0)) p += 16 + (u64(p + 8) + 7) / 8 * 8;
  if (p + 16 > end || end > bytes.size()) return -1;
  if (part == HeapPart::kCollectionSize)
    for (int b = 0; b < 8; ++b) bytes[at + 8 + b] = static_cast<char>(0xff);
  else
    for (int b = 0; b < 8; ++b) bytes[p + 8 + b] = 0;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return static_cast<int64_t>(at);
}

}  // namespace ig::test
