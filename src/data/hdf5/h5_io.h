#pragma once
// Thin RAII and typed read/write helpers over the HDF5 C API, used by the
// demo reader and writer. Every function here expects the caller to hold
// h5_lock() (data/hdf5/h5_lock.h); none of them takes it itself, so a caller can
// do a whole sequence of calls under one lock.
//
// Errors are ig::Error naming `file` and the dataset path, with HDF5's own
// innermost message appended where it says something useful.
#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "data/array.h"

namespace ig::h5 {

// Owns one HDF5 identifier (file, group, dataset, dataspace, type, plist)
// and closes it with the matching H5?close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();
  hid_t release() {  // gives up ownership without closing
    hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
};

// The innermost message on HDF5's current error stack ("" if none), e.g.
// "truncated file: eof = 96, sblock->base_addr = 0, stored_eof = 800".
std::string last_error_detail();

// Structure.
bool link_exists(hid_t loc, const std::string& name);
bool is_group(hid_t loc, const std::string& name);    // false if absent
bool is_dataset(hid_t loc, const std::string& name);  // false if absent
std::vector<std::string> child_names(hid_t group);    // in name order
Handle open_group(hid_t loc, const std::string& name, const std::string& file);
Handle open_dataset(hid_t loc, const std::string& name, const std::string& file, const std::string& where);
// libhdf5 converts values through a buffer of at least one value of the
// file's type, allocated before anything else fails: a corrupt datatype
// size (the fuzzer's: 3388997636 bytes) is refused here first. Numbers of
// more than 8 bytes are not ours to read anyway.
void check_value_size(hid_t dataset, const std::string& file, const std::string& where);
std::vector<int64_t> shape_of(hid_t dataset);

// Element classes the readers accept.
enum class Kind { Float, Integer, Bool, Other };
// Bool means an enum over a 1-byte integer with members FALSE and TRUE, as
// h5py/numpy writes numpy.bool_.
Kind kind_of(hid_t dataset);

// Whole-dataset reads with conversion to the requested element type.
// Floats: any float or integer dataset. Bools: h5py's bool enum, or any
// integer dataset (nonzero = true). Int32: any integer dataset.
Array<float> read_floats(hid_t loc, const std::string& name, const std::string& file, const std::string& where);
std::vector<uint8_t> read_bools(hid_t loc, const std::string& name, const std::string& file, const std::string& where);
std::vector<int32_t> read_int32(hid_t loc, const std::string& name, const std::string& file, const std::string& where);
Array<uint8_t> read_uint8(hid_t loc, const std::string& name, const std::string& file, const std::string& where);

// h5py's bool type: enum over native int8, FALSE = 0, TRUE = 1.
Handle bool_type();

// Writes. Objects are created without modification times so that the same
// content always gives the same bytes (deterministic output files).
// A new file (truncating): root group without times, STRONG close degree so
// H5Fclose really flushes and closes it even if a handle were still open.
Handle create_file(const std::string& path, const std::string& file);
// Closes a file made by create_file and reports a failed flush (disk full)
// as ig::Error. On failure the library's copy of the file is torn down all
// the same, so nothing is left for HDF5's exit handler to flush again.
void close_file(Handle& f, const std::string& file);
Handle create_group(hid_t loc, const std::string& name, const std::string& file);
struct DatasetOptions {
  std::vector<int64_t> chunk;  // empty: contiguous
  int deflate = 0;             // 0: no compression, else zlib level 1-9
};
void write_dataset(hid_t loc, const std::string& name, hid_t mem_type, hid_t file_type,
                   const std::vector<int64_t>& shape, const void* data, const std::string& file,
                   const DatasetOptions& opt = {});
void write_int_attribute(hid_t loc, const std::string& name, int64_t value, const std::string& file);
void write_string_attribute(hid_t loc, const std::string& name, const std::string& value, const std::string& file);
// The value of a string attribute: nullopt if absent, "" for a null
// variable-length value, ig::Error if present but not one string. Runs none
// of the byte checks, which walk the file: the caller has run
// check_attributes on loc and, for variable-length values,
// check_global_heaps on its file, once for all the attributes it reads.
std::optional<std::string> read_string_attribute_unchecked(hid_t loc, const std::string& name,
                                                           const std::string& file);
// The same behind both checks, "" if absent: for a reader of one attribute.
std::string read_string_attribute(hid_t loc, const std::string& name, const std::string& file);
// Bytes the dataset occupies in the file (after compression).
int64_t storage_bytes(hid_t dataset);

}  // namespace ig::h5
