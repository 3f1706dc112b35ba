#include "data/hdf5/global_heap_check.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/error.h"
#include "data/hdf5/hdf5_bytes.h"

namespace ig::h5 {

namespace {

// The walk of H5HG__cache_heap_deserialize (libhdf5 1.10, H5HGcache.c) over
// one collection's bytes: "" if it ends, else why it would not.
std::string walk(const std::vector<unsigned char>& c, size_t length_bytes, uint64_t* at) {
  const uint64_t header = 8 + length_bytes, object_header = 8 + length_bytes;
  const uint64_t size = c.size();
  uint64_t p = header;
  while (p < size) {
    if (p + object_header > size) break;  // too small for an object: free space to the end
    const uint64_t idx = decode(&c[p], 2), n = decode(&c[p + 8], length_bytes);
    *at = p;
    if (idx > 0 && n > size) return "object " + std::to_string(idx) + " of " + std::to_string(n) + " bytes runs past it";
    // Objects are padded to 8 bytes; the free-space object (index 0) is
    // not, and its size includes its header.
    const uint64_t need = idx > 0 ? object_header + ((n + 7) / 8) * 8 : n;
    if (need == 0) return "a free-space object of size 0 (libhdf5 would loop for ever)";
    if (need > size - p) return "object " + std::to_string(idx) + " of " + std::to_string(n) + " bytes runs past it";
    p += need;
  }
  return "";
}

}  // namespace

void check_global_heaps(hid_t file, const std::string& path, const std::string& field) {
  const size_t length_bytes = format_sizes(file).length;
  if (length_bytes < 1 || length_bytes > 8) return;  // libhdf5 refuses such a file itself
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // libhdf5 has it open; its own read reports the error
  in.seekg(0, std::ios::end);
  const uint64_t file_size = static_cast<uint64_t>(in.tellg());
  // Every "GCOL" in the file, read in blocks overlapping by 3 bytes: the
  // collections' addresses are only known from the values that point at
  // them, so each candidate is walked (bytes that merely look like one, in
  // a dataset, would have to walk wrong too to be refused).
  constexpr size_t kBlock = 1 << 20;
  std::vector<char> block(kBlock);
  std::vector<uint64_t> found;
  uint64_t start = 0;  // the file offset of block[0]
  size_t kept = 0;     // bytes carried over from the previous block
  in.seekg(0);
  while (true) {
    in.read(block.data() + kept, static_cast<std::streamsize>(kBlock - kept));
    const size_t got = kept + static_cast<size_t>(in.gcount());
    const char* b = block.data();
    for (const char* s = b; got >= 4 && (s = static_cast<const char*>(memmem(s, got - (s - b), "GCOL", 4))); ++s)
      found.push_back(start + static_cast<uint64_t>(s - b));
    if (got < kBlock) break;  // the end of the file
    kept = 3;  // a signature across the boundary (none fits in 3 bytes, so none is found twice)
    std::memmove(block.data(), b + got - kept, kept);
    start += got - kept;
  }
  in.clear();
  const uint64_t header = 8 + length_bytes;
  for (const uint64_t at : found) {
    std::vector<unsigned char> h(header);
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(reinterpret_cast<char*>(h.data()), static_cast<std::streamsize>(header))) {
      in.clear();
      continue;
    }
    if (h[4] != 1) continue;  // not version 1: libhdf5 refuses it with an error
    const uint64_t size = decode(&h[8], length_bytes);
    if (size < header || size > file_size - at) continue;  // libhdf5 fails to read it: an error, not a hang
    std::vector<unsigned char> c(size);
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(reinterpret_cast<char*>(c.data()), static_cast<std::streamsize>(size))) {
      in.clear();
      continue;
    }
    uint64_t object = 0;
    const std::string why = walk(c, length_bytes, &object);
    if (!why.empty())
      fail(path, field,
           "corrupt global heap collection at byte " + std::to_string(at) + ": " + why + " (at byte " +
               std::to_string(at + object) + ")");
  }
}

}  // namespace ig::h5
