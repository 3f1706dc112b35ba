#pragma once
// Corrupts a version 1 object header (h5py's default, ManiSkill2's files)
// the way the fuzzer's out-of-memory input did (docs/reliability.md,
// Fuzzing): a chunk size libhdf5 1.10 allocates before it reads the chunk
// is set to 4261412184 bytes (the fuzzer's value), either the header's
// first chunk or, with its first message turned into a continuation
// message, a continuation chunk. The header is found by the caller (the
// version 0 superblock's root entry, `root_object_header`, or h5py), not by
// the guard under test.
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace ig::test {

constexpr uint64_t kHugeChunk = 4261412184;

// kFirstChunkSize, kContinuationLength: a version 1 header (4261412184
// bytes); kV2SizeWidth: a version 2 ("OHDR") header's flags made to say its
// first chunk's size takes 8 bytes, so the size read is whatever 8 bytes
// follow (*size says which); kContinuationDataSize: the first message made
// a continuation message whose data size says 0 while the 16 bytes after
// it still say a chunk of 4261412184 bytes (libhdf5 decodes them anyway;
// the return value is then the message's byte).
// kContinuationAddress: as kContinuationLength, with the chunk's address
// made the undefined address (all bits set; the return value is then the
// message's byte).
enum class HeaderPart { kFirstChunkSize, kContinuationLength, kV2SizeWidth, kContinuationDataSize, kContinuationAddress };

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline uint64_t u64_at(const std::string& b, size_t o) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[o + i]);
  return v;
}

// The root group's object header from a version 0 superblock with 8-byte
// addresses (bytes 64-71: the root entry's header address); -1 otherwise.
inline int64_t root_object_header(const std::string& path) {
  const std::string b = file_bytes(path);
  if (b.size() < 96 || b.compare(0, 4, "\x89HDF") != 0 || b[8] != 0 || b[13] != 8) return -1;
  return static_cast<int64_t>(u64_at(b, 64));
}

// Returns the byte where the corrupt chunk starts (kContinuationDataSize:
// where the continuation message is; the guard's message names it), or -1 if `header` is not a version 1 header whose first
// message has 16 bytes of data.
inline int64_t corrupt_object_header(const std::string& path, uint64_t header, HeaderPart part,
                                     uint64_t* size = nullptr) {
  std::string b = file_bytes(path);
  if (size) *size = kHugeChunk;
  int64_t chunk = -1;
  if (part == HeaderPart::kV2SizeWidth) {
    if (header + 64 > b.size() || b.compare(header, 4, "OHDR") != 0) return -1;
    const unsigned flags = static_cast<unsigned char>(b[header + 5]);
    b[header + 5] = static_cast<char>(flags | 3);
    const size_t at = header + 6 + ((flags & 0x20) ? 16 : 0) + ((flags & 0x10) ? 4 : 0);
    if (size) *size = u64_at(b, at);
    chunk = static_cast<int64_t>(at + 8);
  } else if (header + 32 > b.size() || b[header] != 1) {
    return -1;
  } else if (part == HeaderPart::kFirstChunkSize) {
    for (int i = 0; i < 4; ++i) b[header + 8 + i] = static_cast<char>((kHugeChunk >> (8 * i)) & 0xff);
    chunk = static_cast<int64_t>(header + 16);
  } else {
    const size_t m = header + 16;  // type (2), size (2), flags, reserved (3), data
    if ((static_cast<unsigned char>(b[m + 2]) | static_cast<unsigned char>(b[m + 3]) << 8) < 16) return -1;
    b[m] = 0x10;
    b[m + 1] = 0;
    for (int i = 0; i < 8; ++i) b[m + 16 + i] = static_cast<char>((kHugeChunk >> (8 * i)) & 0xff);
    chunk = static_cast<int64_t>(u64_at(b, m + 8));
    if (part == HeaderPart::kContinuationDataSize) {
      b[m + 2] = b[m + 3] = 0;
      chunk = static_cast<int64_t>(m);
    } else if (part == HeaderPart::kContinuationAddress) {
      for (int i = 0; i < 8; ++i) b[m + 8 + i] = static_cast<char>(0xff);
      chunk = static_cast<int64_t>(m);
    }
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
  return chunk;
}

}  // namespace ig::test
