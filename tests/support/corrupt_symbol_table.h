#pragma once
// Corrupts an old-style root group (h5py's default, ManiSkill2's files) the
// ways the fuzzer's crash did (docs/reliability.md, Fuzzing): one address
// libhdf5 1.10 follows from the group's symbol table is set to the
// undefined address (all bits set), which it reads through a null pointer;
// or the heap's size is set to 2^64 - 1, which it would try to allocate.
// The structures are found from the version 0 superblock's copy of the
// root group's B-tree and heap addresses (its "scratch pad", bytes 80-95
// with 8-byte addresses), not by the walk under test.
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace ig::test {

// kMessageSize: the symbol table message says 0 bytes of data (libhdf5
// decodes its addresses anyway).
// kMessageType: the symbol table message made a null message (type 0), so
// the root is no longer recognisably a group.
enum class SymbolTablePart { kHeapAddress, kHeapDataSegment, kBTreeChild, kHeapSize, kMessageSize, kMessageType };

// Returns the byte offset of the structure that now names the undefined
// address (the symbol table message, the local heap, the B-tree node), or
// -1 if the file is not a version 0 superblock with an old-style root.
inline int64_t corrupt_symbol_table(const std::string& path, SymbolTablePart part) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  if (bytes.size() < 96 || bytes.compare(0, 4, "\x89HDF") != 0 || bytes[8] != 0 || bytes[13] != 8) return -1;
  auto u64 = [&](size_t o) {
    uint64_t v = 0;
    for (int b = 7; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(bytes[o + b]);
    return v;
  };
  auto undefine = [&](size_t o) {
    for (int b = 0; b < 8; ++b) bytes[o + b] = '\xff';
  };
  const uint64_t btree = u64(80), heap = u64(88);
  if (heap + 32 > bytes.size() || bytes.compare(heap, 4, "HEAP") != 0 || btree + 40 > bytes.size() ||
      bytes.compare(btree, 4, "TREE") != 0)
    return -1;
  int64_t at = -1;
  switch (part) {
    case SymbolTablePart::kHeapAddress: {  // in the root object header's symbol table message
      const size_t m = bytes.find(bytes.substr(80, 16), 96);
      if (m == std::string::npos) return -1;
      undefine(m + 8);
      at = static_cast<int64_t>(m) - 8;  // the message starts with its 8-byte header
      break;
    }
    case SymbolTablePart::kMessageSize: {  // the message header's 2-byte data size
      const size_t m = bytes.find(bytes.substr(80, 16), 96);
      if (m == std::string::npos) return -1;
      bytes[m - 6] = bytes[m - 5] = 0;
      at = static_cast<int64_t>(m) - 8;
      break;
    }
    case SymbolTablePart::kMessageType: {  // the message header's 2-byte type
      const size_t m = bytes.find(bytes.substr(80, 16), 96);
      if (m == std::string::npos) return -1;
      bytes[m - 8] = bytes[m - 7] = 0;
      at = static_cast<int64_t>(m) - 8;
      break;
    }
    case SymbolTablePart::kHeapDataSegment:
      undefine(heap + 24);
      at = static_cast<int64_t>(heap);
      break;
    case SymbolTablePart::kHeapSize:  // not undefined: 2^64 - 1 bytes, past the end
      undefine(heap + 8);
      at = static_cast<int64_t>(heap);
      break;
    case SymbolTablePart::kBTreeChild:  // signature, type, level, entries, 2 siblings, key 0, child 0
      undefine(btree + 32);
      at = static_cast<int64_t>(btree);
      break;
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return at;
}

}  // namespace ig::test
