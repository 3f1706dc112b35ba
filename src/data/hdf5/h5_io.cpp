#include "data/hdf5/h5_io.h"

#include <algorithm>

#include "core/error.h"
#include "data/hdf5/global_heap_check.h"
#include "data/hdf5/object_header_check.h"
#include "data/hdf5/symbol_table_check.h"

namespace ig::h5 {

void Handle::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    default: break;
  }
  id_ = -1;
}

namespace {

herr_t keep_innermost(unsigned n, const H5E_error2_t* err, void* out) {
  // The stack is walked from the innermost call outwards: keep the first.
  auto* s = static_cast<std::string*>(out);
  if (n == 0 && err->desc) *s = err->desc;
  return 0;
}

// HDF5's write errors span lines ("file write failed: time = ...\n,
// filename = ..., errno = 28, error message = 'No space left on device',
// ..."): keep what a user needs, on one line.
std::string one_line(std::string s) {
  const std::string tag = "error message = '";
  const size_t at = s.find(tag);
  if (at != std::string::npos) {
    const size_t end = s.find('\'', at + tag.size());
    const size_t colon = s.find(':');
    const std::string head = colon != std::string::npos && colon < at ? s.substr(0, colon) + ": " : "";
    s = head + s.substr(at + tag.size(), end == std::string::npos ? std::string::npos : end - at - tag.size());
  }
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

[[noreturn]] void fail_h5(const std::string& file, const std::string& where, const std::string& what) {
  std::string detail = last_error_detail();
  fail(file, where, detail.empty() ? what : what + " (" + detail + ")");
}

std::string join(const std::string& where, const std::string& name) { return where.empty() ? name : where + "/" + name; }

}  // namespace

std::string last_error_detail() {
  std::string s;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &s);
  H5Eclear2(H5E_DEFAULT);
  return one_line(s);
}

bool link_exists(hid_t loc, const std::string& name) {
  // H5Lexists only checks the last path component; our names are single
  // components or checked component by component by the callers.
  return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0;
}

static H5O_type_t object_type(hid_t loc, const std::string& name) {
  if (!link_exists(loc, name)) return H5O_TYPE_UNKNOWN;
  H5O_info_t info;
  check_child_object_header(loc, name);  // libhdf5 reads its header next (data/hdf5/object_header_check.h)
  if (H5Oget_info_by_name(loc, name.c_str(), &info, H5P_DEFAULT) < 0) {
    H5Eclear2(H5E_DEFAULT);
    return H5O_TYPE_UNKNOWN;
  }
  return info.type;
}

bool is_group(hid_t loc, const std::string& name) { return object_type(loc, name) == H5O_TYPE_GROUP; }
bool is_dataset(hid_t loc, const std::string& name) { return object_type(loc, name) == H5O_TYPE_DATASET; }

std::vector<std::string> child_names(hid_t group) {
  std::vector<std::string> names;
  H5Literate(
      group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &names);
  return names;
}

Handle open_group(hid_t loc, const std::string& name, const std::string& file) {
  check_child_object_header(loc, name);
  Handle g(H5Gopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!g.valid()) fail_h5(file, name, "cannot open group");
  check_symbol_table(g.get(), file, name);  // before its links are used (data/hdf5/symbol_table_check.h)
  return g;
}

Handle open_dataset(hid_t loc, const std::string& name, const std::string& file, const std::string& where) {
  if (!link_exists(loc, name)) fail(file, join(where, name), "missing dataset");
  if (!is_dataset(loc, name)) fail(file, join(where, name), "is not a dataset");
  check_child_object_header(loc, name);
  Handle d(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail_h5(file, join(where, name), "cannot open dataset");
  return d;
}

std::vector<int64_t> shape_of(hid_t dataset) {
  Handle space(H5Dget_space(dataset));
  const int n = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(std::max(n, 0));
  if (n > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return std::vector<int64_t>(dims.begin(), dims.end());
}

void check_value_size(hid_t dataset, const std::string& file, const std::string& where) {
  Handle type(H5Dget_type(dataset));
  const size_t n = type.valid() ? H5Tget_size(type.get()) : 0;
  if (n == 0 || n > 8)
    fail(file, where, "values of " + std::to_string(n) + " bytes each (corrupt datatype?); numbers here have 1 to 8");
}

static bool is_bool_enum(hid_t type) {
  if (H5Tget_class(type) != H5T_ENUM || H5Tget_size(type) != 1) return false;
  int8_t v = 0;
  return H5Tenum_valueof(type, "TRUE", &v) >= 0 && v == 1 && H5Tenum_valueof(type, "FALSE", &v) >= 0 && v == 0;
}

Kind kind_of(hid_t dataset) {
  Handle type(H5Dget_type(dataset));
  switch (H5Tget_class(type.get())) {
    case H5T_FLOAT: return Kind::Float;
    case H5T_INTEGER: return Kind::Integer;
    case H5T_ENUM: {
      const bool b = is_bool_enum(type.get());
      H5Eclear2(H5E_DEFAULT);
      return b ? Kind::Bool : Kind::Other;
    }
    default: return Kind::Other;
  }
}

namespace {

template <typename T>
std::vector<T> read_all(hid_t ds, hid_t mem_type, const std::string& file, const std::string& where) {
  check_value_size(ds, file, where);
  std::vector<int64_t> shape = shape_of(ds);
  std::vector<T> out(static_cast<size_t>(Array<T>::count(shape)));
  if (!out.empty() && H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail_h5(file, where, "cannot read data (file damaged?)");
  return out;
}

}  // namespace

Array<float> read_floats(hid_t loc, const std::string& name, const std::string& file, const std::string& where) {
  Handle ds = open_dataset(loc, name, file, where);
  const std::string path = join(where, name);
  const Kind k = kind_of(ds.get());
  if (k != Kind::Float && k != Kind::Integer) fail(file, path, "expected a numeric dataset");
  Array<float> a;
  a.shape = shape_of(ds.get());
  a.data = read_all<float>(ds.get(), H5T_NATIVE_FLOAT, file, path);
  return a;
}

std::vector<uint8_t> read_bools(hid_t loc, const std::string& name, const std::string& file, const std::string& where) {
  Handle ds = open_dataset(loc, name, file, where);
  const std::string path = join(where, name);
  const Kind k = kind_of(ds.get());
  std::vector<int8_t> raw;
  if (k == Kind::Bool) {
    // Read the enum's raw bytes (1 byte, no byte order): FALSE=0, TRUE=1.
    Handle type(H5Dget_type(ds.get()));
    Handle native(H5Tget_native_type(type.get(), H5T_DIR_ASCEND));
    raw = read_all<int8_t>(ds.get(), native.get(), file, path);
  } else if (k == Kind::Integer) {
    raw = read_all<int8_t>(ds.get(), H5T_NATIVE_INT8, file, path);
  } else {
    fail(file, path, "expected a bool dataset (h5py bool enum or uint8/int8)");
  }
  std::vector<uint8_t> out(raw.size());
  std::transform(raw.begin(), raw.end(), out.begin(), [](int8_t v) { return v != 0 ? 1 : 0; });
  return out;
}

std::vector<int32_t> read_int32(hid_t loc, const std::string& name, const std::string& file, const std::string& where) {
  Handle ds = open_dataset(loc, name, file, where);
  const std::string path = join(where, name);
  if (kind_of(ds.get()) != Kind::Integer) fail(file, path, "expected an integer dataset");
  return read_all<int32_t>(ds.get(), H5T_NATIVE_INT32, file, path);
}

Array<uint8_t> read_uint8(hid_t loc, const std::string& name, const std::string& file, const std::string& where) {
  Handle ds = open_dataset(loc, name, file, where);
  const std::string path = join(where, name);
  if (kind_of(ds.get()) != Kind::Integer) fail(file, path, "expected a uint8 dataset");
  Array<uint8_t> a;
  a.shape = shape_of(ds.get());
  a.data = read_all<uint8_t>(ds.get(), H5T_NATIVE_UINT8, file, path);
  return a;
}

Handle bool_type() {
  Handle t(H5Tenum_create(H5T_NATIVE_INT8));
  int8_t v = 0;
  H5Tenum_insert(t.get(), "FALSE", &v);
  v = 1;
  H5Tenum_insert(t.get(), "TRUE", &v);
  return t;
}

Handle create_file(const std::string& path, const std::string& file) {
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  H5Pset_obj_track_times(fcpl.get(), 0);
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()));
  if (!f.valid()) fail_h5(file, "", "cannot create HDF5 file");
  return f;
}

void close_file(Handle& f, const std::string& file) {
  if (!f.valid()) return;
  if (H5Fclose(f.release()) < 0) fail_h5(file, "", "cannot finish writing the HDF5 file (disk full?)");
}

Handle create_group(hid_t loc, const std::string& name, const std::string& file) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_obj_track_times(gcpl.get(), 0);
  Handle g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!g.valid()) fail_h5(file, name, "cannot create group");
  return g;
}

void write_dataset(hid_t loc, const std::string& name, hid_t mem_type, hid_t file_type,
                   const std::vector<int64_t>& shape, const void* data, const std::string& file,
                   const DatasetOptions& opt) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(dcpl.get(), 0);
  const bool nonempty = Array<char>::count(shape) > 0;
  if (!opt.chunk.empty() && nonempty) {
    std::vector<hsize_t> chunk(opt.chunk.begin(), opt.chunk.end());
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    if (opt.deflate > 0) H5Pset_deflate(dcpl.get(), static_cast<unsigned>(opt.deflate));
  }
  Handle ds(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
  if (!ds.valid()) fail_h5(file, name, "cannot create dataset");
  if (nonempty && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail_h5(file, name, "cannot write dataset (disk full?)");
}

void write_int_attribute(hid_t loc, const std::string& name, int64_t value, const std::string& file) {
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate2(loc, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_INT64, &value) < 0) fail_h5(file, name, "cannot write attribute");
}

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value, const std::string& file) {
  Handle space(H5Screate(H5S_SCALAR));
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  Handle attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  const char* p = value.c_str();
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), &p) < 0) fail_h5(file, name, "cannot write attribute");
}

std::optional<std::string> read_string_attribute_unchecked(hid_t loc, const std::string& name,
                                                           const std::string& file) {
  const htri_t exists = H5Aexists(loc, name.c_str());
  if (exists < 0) fail_h5(file, "attribute " + name, "cannot read");
  if (exists == 0) return std::nullopt;
  Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT));
  Handle type(H5Aget_type(attr.get()));
  Handle space(H5Aget_space(attr.get()));
  if (!attr.valid() || H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1)
    fail(file, "attribute " + name, "expected one string");
  // Read in the file's character set: h5py writes UTF-8, and libhdf5 has no
  // conversion from it to ASCII ("no appropriate function for conversion path").
  const H5T_cset_t cset = H5Tget_cset(type.get());
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem(H5Tcopy(H5T_C_S1));
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), cset);
    char* p = nullptr;
    if (H5Aread(attr.get(), mem.get(), &p) < 0) fail_h5(file, "attribute " + name, "cannot read");
    // A zero-length value can come back as a null pointer (fuzz_scores found
    // the C++ API handing it to strlen): it is the empty string.
    std::string v = p != nullptr ? std::string(p) : std::string();
    H5free_memory(p);
    return v;
  }
  const size_t n = H5Tget_size(type.get());
  if (n == 0 || n > (1u << 20)) fail(file, "attribute " + name, "string of unreasonable size");
  std::string v(n, '\0');
  Handle mem(H5Tcopy(H5T_C_S1));
  H5Tset_size(mem.get(), n);
  H5Tset_cset(mem.get(), cset);
  // Null-padded, not H5T_C_S1's null-terminated: converting to a
  // null-terminated string of the same size would drop the last character
  // of a value that fills all n bytes (h5py's np.bytes_ attributes do).
  H5Tset_strpad(mem.get(), H5T_STR_NULLPAD);
  if (H5Aread(attr.get(), mem.get(), v.data()) < 0) fail_h5(file, "attribute " + name, "cannot read");
  v.erase(std::find(v.begin(), v.end(), '\0'), v.end());  // fixed-length strings may carry NUL padding
  return v;
}

std::string read_string_attribute(hid_t loc, const std::string& name, const std::string& file) {
  check_attributes(loc, file);  // before libhdf5 decodes them (data/hdf5/object_header_check.h)
  if (H5Aexists(loc, name.c_str()) > 0) {
    // A variable-length value lives in a global heap collection; a corrupt
    // one would make H5Aread spin for ever (data/hdf5/global_heap_check.h).
    Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT));
    Handle type(H5Aget_type(attr.get()));
    if (type.valid() && H5Tis_variable_str(type.get()) > 0) {
      Handle owner(H5Iget_file_id(attr.get()));
      if (owner.valid()) check_global_heaps(owner.get(), file, "attribute " + name);
    }
  }
  H5Eclear2(H5E_DEFAULT);
  return read_string_attribute_unchecked(loc, name, file).value_or("");
}

int64_t storage_bytes(hid_t dataset) { return static_cast<int64_t>(H5Dget_storage_size(dataset)); }

}  // namespace ig::h5
