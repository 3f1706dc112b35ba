#include "data/hdf5/global_heap_check.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <vector>

#include "core/error.h"
#include "data/hdf5/hdf5_bytes.h"

namespace ig::h5 {

namespace {

// The walk of H5HG__cache_heap_deserialize (libhdf5 1.10, H5HGcache.c) over
// one collection's bytes: "" if it ends, else why it would not. Where it
// ends, *objects has each object's index and size (the free space, index
// 0, left out).
std::string walk(const std::vector<unsigned char>& c, size_t length_bytes, uint64_t* at,
                 std::map<uint64_t, uint64_t>* objects = nullptr) {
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
    if (objects && idx > 0) (*objects)[idx] = n;
    p += need;
  }
  return "";
}

// The size of the collection at byte `at`; 0 where libhdf5 would refuse
// it itself (no signature, another version, smaller than its header).
uint64_t collection_size(FileBytes& bytes, uint64_t at, size_t length_bytes) {
  const uint64_t header = 8 + length_bytes;
  std::vector<unsigned char> h;
  if (!bytes.read(at, header, &h) || !std::equal(h.begin(), h.begin() + 4, "GCOL") || h[4] != 1) return 0;
  const uint64_t size = decode(&h[8], length_bytes);
  return size < header ? 0 : size;
}

// Walks the collection at byte `at` (its bytes c), throwing where libhdf5's
// walk would not end or would read past it.
void walk_or_fail(const std::vector<unsigned char>& c, size_t length_bytes, uint64_t at, const std::string& path,
                  const std::string& field, std::map<uint64_t, uint64_t>* objects = nullptr) {
  uint64_t object = 0;
  const std::string why = walk(c, length_bytes, &object, objects);
  if (!why.empty())
    fail(path, field,
         "corrupt global heap collection at byte " + std::to_string(at) + ": " + why + " (at byte " +
             std::to_string(at + object) + ")");
}

}  // namespace

void check_global_heaps(hid_t file, const std::string& path, const std::string& field) {
  const size_t length_bytes = format_sizes(file).length;
  if (length_bytes < 1 || length_bytes > 8) return;  // libhdf5 refuses such a file itself
  FileBytes bytes(path);
  if (!bytes.ok()) return;  // libhdf5 has it open; its own read reports the error
  // Every "GCOL" in the file, read in blocks overlapping by 3 bytes: the
  // collections' addresses are only known from the values that point at
  // them, so each candidate is walked (bytes that merely look like one, in
  // a dataset, would have to walk wrong too to be refused). A signature
  // across a boundary is found once: none fits in the 3 bytes carried over.
  constexpr uint64_t kBlock = 1 << 20, kOverlap = 3;
  std::vector<unsigned char> block;
  std::vector<uint64_t> found;
  for (uint64_t start = 0; start < bytes.size(); start += kBlock - kOverlap) {
    if (!bytes.read(start, std::min(kBlock, bytes.size() - start), &block)) return;
    const char* b = reinterpret_cast<const char*>(block.data());
    const size_t got = block.size();
    for (const char* s = b; got >= 4 && (s = static_cast<const char*>(memmem(s, got - (s - b), "GCOL", 4))); ++s)
      found.push_back(start + static_cast<uint64_t>(s - b));
    if (start + got >= bytes.size()) break;
  }
  std::vector<unsigned char> c;
  for (const uint64_t at : found) {
    const uint64_t size = collection_size(bytes, at, length_bytes);
    if (size == 0) continue;  // libhdf5 refuses it with an error
    // libhdf5 checks that a collection ends inside the file (its end of
    // allocation) as address + size, which wraps for a size near 2^64 and
    // passes: it then asks realloc for that size (fuzz_scores, Run 7:
    // 2^64 - 1 bytes, an ASan report; elsewhere a failed allocation). Past
    // the end otherwise, libhdf5 refuses it: an error, not a hang, and
    // bytes that only look like a collection (in a dataset) are not
    // refused for it.
    if (size > ~uint64_t{0} - at)
      fail(path, field,
           "corrupt global heap collection at byte " + std::to_string(at) + ": a size of " + std::to_string(size) +
               " bytes (libhdf5 would try to allocate it)");
    if (!bytes.read(at, size, &c)) continue;
    walk_or_fail(c, length_bytes, at, path, field);
  }
}

void check_global_heap_object(FileBytes& bytes, const FormatSizes& sizes, uint64_t address, uint64_t index,
                              uint64_t most, const std::string& path, const std::string& field) {
  if (sizes.length < 1 || sizes.length > 8 || sizes.base > bytes.size() || address > bytes.size() - sizes.base)
    return;
  const uint64_t at = sizes.base + address;
  const uint64_t size = collection_size(bytes, at, sizes.length);
  std::vector<unsigned char> c;
  // none, or past the end: libhdf5 refuses it (a size that wraps: check_global_heaps)
  if (size == 0 || !bytes.read(at, size, &c)) return;
  std::map<uint64_t, uint64_t> objects;
  walk_or_fail(c, sizes.length, at, path, field, &objects);
  const std::string where = "corrupt global heap reference: the value names object " + std::to_string(index) +
                            " of the collection at byte " + std::to_string(at);
  const auto it = objects.find(index);
  if (it == objects.end()) fail(path, field, where + ", which has no such object");
  if (it->second > most)
    fail(path, field,
         where + ", whose " + std::to_string(it->second) + " bytes are more than the value's " + std::to_string(most));
}

}  // namespace ig::h5
