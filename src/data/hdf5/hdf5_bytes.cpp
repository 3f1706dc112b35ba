#include "data/hdf5/hdf5_bytes.h"

namespace ig::h5 {

uint64_t decode(const unsigned char* p, size_t n) {
  uint64_t v = 0;
  for (size_t i = n; i-- > 0;) v = (v << 8) | p[i];
  return v;
}

FormatSizes format_sizes(hid_t file) {
  FormatSizes s;
  const hid_t fcpl = H5Fget_create_plist(file);
  if (fcpl >= 0) {
    hsize_t userblock = 0;
    H5Pget_sizes(fcpl, &s.address, &s.length);
    if (H5Pget_userblock(fcpl, &userblock) >= 0) s.base = userblock;
    H5Pclose(fcpl);
  }
  return s;
}

FileBytes::FileBytes(const std::string& path) : in_(path, std::ios::binary) {
  if (!in_) return;
  in_.seekg(0, std::ios::end);
  const std::streamoff end = in_.tellg();
  if (end > 0) size_ = static_cast<uint64_t>(end);
}

bool FileBytes::read(uint64_t at, uint64_t n, std::vector<unsigned char>* out) {
  out->clear();
  if (at > size_ || n > size_ - at) return false;
  out->resize(n);
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(at));
  if (!in_.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(n))) {
    out->clear();
    return false;
  }
  return true;
}

}  // namespace ig::h5
