#include "data/hdf5/symbol_table_check.h"

#include <algorithm>
#include <set>
#include <vector>

#include "core/error.h"
#include "data/hdf5/hdf5_bytes.h"
#include "data/hdf5/object_header_check.h"

namespace ig::h5 {

namespace {

// The HDF5 file format's layouts (version 0/1 structures, libhdf5 1.10).
constexpr uint16_t kSymbolTableMessage = 0x11;
constexpr size_t kMaxNodes = 100000;

class Walker {
 public:
  Walker(hid_t group, const std::string& path, const std::string& field)
      : path_(path), field_(field), bytes_(path) {
    hid_t file = H5Iget_file_id(group);
    if (file >= 0) {
      sizes_ = format_sizes(file);
      H5Fclose(file);
    }
  }

  void check(hid_t group) {
    if (!bytes_.ok() || sizes_.address < 2 || sizes_.address > 8 || sizes_.length < 2 || sizes_.length > 8) return;
    H5O_info_t info;
    if (H5Oget_info2(group, &info, H5O_INFO_BASIC) < 0) {
      H5Eclear2(H5E_DEFAULT);
      return;  // libhdf5 could not read the header: it will say so itself
    }
    uint64_t message = 0, btree = 0, heap = 0;
    if (!find_symbol_table(sizes_.base + info.addr, &message, &btree, &heap)) return;  // a new-style group
    if (undefined(btree)) corrupt("the symbol table message at byte " + std::to_string(message), "B-tree");
    if (undefined(heap)) corrupt("the symbol table message at byte " + std::to_string(message), "local heap");
    check_heap(sizes_.base + heap);
    check_btree(sizes_.base + btree);
  }

 private:
  const std::string& path_;
  const std::string& field_;
  FileBytes bytes_;
  FormatSizes sizes_;
  std::vector<unsigned char> buf_;

  uint64_t address(const unsigned char* p) const { return decode(p, sizes_.address); }
  bool undefined(uint64_t a) const {
    return sizes_.address == 8 ? a == ~uint64_t{0} : a == (uint64_t{1} << (8 * sizes_.address)) - 1;
  }
  [[noreturn]] void corrupt(const std::string& where, const std::string& what) const {
    fail(path_, field_, "corrupt old-style group: " + where + " gives the undefined address for its " + what);
  }

  // The symbol table message among the messages of the object header at
  // `header` and its continuation chunks.
  bool find_symbol_table(uint64_t header, uint64_t* message, uint64_t* btree, uint64_t* heap) {
    bool found = false;
    for_each_message(bytes_, sizes_, header, path_, field_, [&](const HeaderMessage& m) {
      if (m.type != kSymbolTableMessage) return true;
      // libhdf5 decodes the two addresses whatever the message's size says,
      // from the bytes after it (fuzz_demo_h5: a size of 0, then a heap
      // address whose heap claims 2^62 bytes)
      if (m.size < 2 * sizes_.address)
        fail(path_, field_,
             "corrupt old-style group: the symbol table message at byte " + std::to_string(m.at) + " has " +
                 std::to_string(m.size) + " bytes of data, not " + std::to_string(2 * sizes_.address));
      *message = m.at;
      *btree = address(m.data);
      *heap = address(m.data + sizes_.address);
      found = true;
      return false;
    });
    return found;
  }

  // n bytes at `at` into buf_ if they start with the 4-byte signature and
  // version (or type) 0, the two structures this walk reads.
  bool read_structure(uint64_t at, uint64_t n, const char* signature) {
    return bytes_.read(at, n, &buf_) && buf_.size() >= 5 && std::equal(buf_.begin(), buf_.begin() + 4, signature) &&
           buf_[4] == 0;
  }

  // A local heap's prefix: "HEAP", version 0, 3 reserved bytes, the data
  // segment's size (length), the free list's offset (length), the data
  // segment's address.
  void check_heap(uint64_t at) {
    const uint64_t prefix = 8 + 2 * sizes_.length + sizes_.address;
    if (!read_structure(at, prefix, "HEAP")) return;  // libhdf5 refuses it with an error
    const uint64_t data_size = decode(&buf_[8], sizes_.length), data = address(&buf_[8 + 2 * sizes_.length]);
    if (data_size == 0) return;
    if (undefined(data)) corrupt("the local heap at byte " + std::to_string(at), "data segment");
    // libhdf5 would allocate the size before finding it past the end (an
    // error, but after asking for up to 2^64 bytes)
    if (sizes_.base + data > bytes_.size() || data_size > bytes_.size() - sizes_.base - data)
      fail(path_, field_,
           "corrupt old-style group: the local heap at byte " + std::to_string(at) + " gives a data segment of " +
               std::to_string(data_size) + " bytes that runs past the end of the file (" +
               std::to_string(bytes_.size()) + " bytes)");
  }

  // Version 1 B-tree nodes of a group: "TREE", type 0, level, entries used
  // (2 bytes), left and right siblings, then key, child, key, ... key; a
  // key is a heap offset (length), a child a node (level > 0) or a symbol
  // node (level 0), whose own bad addresses libhdf5 reports.
  void check_btree(uint64_t root) {
    std::vector<uint64_t> todo = {root};
    std::set<uint64_t> seen;
    while (!todo.empty() && seen.size() < kMaxNodes) {
      const uint64_t at = todo.back();
      todo.pop_back();
      if (!seen.insert(at).second) continue;
      const uint64_t head = 8 + 2 * sizes_.address;
      if (!read_structure(at, head, "TREE")) continue;
      const int level = buf_[5];
      const uint64_t entries = decode(&buf_[6], 2);
      const uint64_t step = sizes_.length + sizes_.address;
      if (!bytes_.read(at + head, entries * step + sizes_.length, &buf_)) continue;
      for (uint64_t i = 0; i < entries; ++i) {
        const uint64_t child = address(&buf_[i * step + sizes_.length]);
        if (undefined(child))
          corrupt("the B-tree node at byte " + std::to_string(at), "child " + std::to_string(i));
        if (level > 0) todo.push_back(sizes_.base + child);
      }
    }
  }
};

}  // namespace

void check_symbol_table(hid_t group, const std::string& path, const std::string& field) {
  Walker(group, path, field).check(group);
}

}  // namespace ig::h5
