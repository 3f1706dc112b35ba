#pragma once
// Reading libhdf5's on-disk structures by hand, for the guards that walk
// them before libhdf5 does (data/hdf5/global_heap_check.h,
// data/hdf5/symbol_table_check.h): HDF5's integers, its address and length
// widths, and reads at a file offset that fail softly (a structure that
// cannot be read is left to libhdf5, which reports it).
#include <hdf5.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace ig::h5 {

// Little-endian unsigned integer of n bytes (HDF5's encoding).
uint64_t decode(const unsigned char* p, size_t n);

// The file's address and length widths (bytes) and its base address (the
// user block's size: addresses in the file are relative to it).
struct FormatSizes {
  size_t address = 8, length = 8;
  uint64_t base = 0;
};
FormatSizes format_sizes(hid_t file);

// The file's bytes at absolute offsets.
class FileBytes {
 public:
  explicit FileBytes(const std::string& path);
  bool ok() const { return size_ > 0; }
  uint64_t size() const { return size_; }
  // n bytes at `at` into *out; false (and *out empty) past the end.
  bool read(uint64_t at, uint64_t n, std::vector<unsigned char>* out);

 private:
  std::ifstream in_;
  uint64_t size_ = 0;
};

}  // namespace ig::h5
