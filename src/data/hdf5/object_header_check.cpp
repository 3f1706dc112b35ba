#include "data/hdf5/object_header_check.h"

#include <algorithm>
#include <vector>

#include "core/error.h"

namespace ig::h5 {

namespace {

// The HDF5 file format's layouts (libhdf5 1.10).
constexpr uint16_t kContinuationMessage = 0x10;
constexpr size_t kMaxChunks = 64;        // a longer continuation chain is left to libhdf5
constexpr uint64_t kMaxChunk = 1 << 20;  // so is a bigger chunk inside the file (v1 messages are < 64 KiB)
const unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

bool undefined(uint64_t a, size_t width) {
  return width == 8 ? a == ~uint64_t{0} : a == (uint64_t{1} << (8 * width)) - 1;
}

[[noreturn]] void past_end(const std::string& path, const std::string& field, uint64_t header, uint64_t start,
                           uint64_t size, uint64_t file_size) {
  fail(path, field,
       "corrupt object header at byte " + std::to_string(header) + ": a chunk of " + std::to_string(size) +
           " bytes at byte " + std::to_string(start) + " runs past the end of the file (" + std::to_string(file_size) +
           " bytes)");
}

bool fits(const FileBytes& bytes, uint64_t start, uint64_t size) {
  return start <= bytes.size() && size <= bytes.size() - start;
}

}  // namespace

bool for_each_v1_message(FileBytes& bytes, const FormatSizes& sizes, uint64_t header, const std::string& path,
                         const std::string& field, const std::function<bool(const HeaderMessage&)>& visit) {
  std::vector<unsigned char> buf;
  // prefix: version 1, reserved, message count (2), reference count (4),
  // the first chunk's size (4), padding to 16
  if (!bytes.read(header, 16, &buf) || buf[0] != 1) return false;
  std::vector<std::pair<uint64_t, uint64_t>> chunks = {{header + 16, decode(&buf[8], 4)}};
  for (size_t c = 0; c < chunks.size() && c < kMaxChunks; ++c) {
    const auto [start, size] = chunks[c];
    if (!fits(bytes, start, size)) past_end(path, field, header, start, size, bytes.size());
    if (size > kMaxChunk || !bytes.read(start, size, &buf)) return true;
    // a message: type (2), data size (2), flags (1), reserved (3), data
    for (uint64_t p = 0; p + 8 <= size;) {
      HeaderMessage m;
      m.type = static_cast<uint16_t>(decode(&buf[p], 2));
      m.size = decode(&buf[p + 2], 2);
      if (m.size > size - p - 8) break;  // libhdf5 reports a message past its chunk
      m.at = start + p;
      m.data = &buf[p + 8];
      if (!visit(m)) return true;
      if (m.type == kContinuationMessage && m.size >= sizes.address + sizes.length) {
        const uint64_t at = decode(m.data, sizes.address);
        if (!undefined(at, sizes.address)) chunks.push_back({sizes.base + at, decode(m.data + sizes.address, sizes.length)});
      }
      p += 8 + m.size;
    }
  }
  return true;
}

void check_object_header(FileBytes& bytes, const FormatSizes& sizes, uint64_t header, const std::string& path,
                         const std::string& field) {
  if (for_each_v1_message(bytes, sizes, header, path, field, [](const HeaderMessage&) { return true; })) return;
  // Version 2: "OHDR", version 2, flags, optional times (16) and attribute
  // phase change values (4), then the first chunk's size in 1, 2, 4 or 8
  // bytes (flags bits 0-1), the chunk, a 4-byte checksum.
  std::vector<unsigned char> buf;
  if (!bytes.read(header, 6, &buf) || !std::equal(buf.begin(), buf.begin() + 4, "OHDR") || buf[4] != 2) return;
  const unsigned flags = buf[5];
  const uint64_t width = uint64_t{1} << (flags & 3);
  const uint64_t size_at = header + 6 + ((flags & 0x20) ? 16 : 0) + ((flags & 0x10) ? 4 : 0);
  if (!bytes.read(size_at, width, &buf)) return;
  const uint64_t size = decode(buf.data(), width);
  if (!fits(bytes, size_at + width, size)) past_end(path, field, header, size_at + width, size, bytes.size());
}

void check_root_object_header(const std::string& path) {
  FileBytes bytes(path);
  std::vector<unsigned char> buf;
  if (!bytes.read(0, 12, &buf) || !std::equal(buf.begin(), buf.begin() + 8, kSignature)) return;
  const unsigned version = buf[8];
  FormatSizes sizes;
  uint64_t addresses = 0, root_at = 0;  // where the superblock's addresses start, where it names the root's header
  if (version <= 1) {
    // sizes of offsets and lengths at 13 and 14; from byte 24 (version 1:
    // 28) the base, free-space, end-of-file and driver addresses, then the
    // root's symbol table entry: its link name offset, its header address
    if (!bytes.read(0, 16, &buf)) return;
    sizes.address = buf[13];
    sizes.length = buf[14];
    addresses = version == 0 ? 24 : 28;
    root_at = addresses + 5 * sizes.address;
  } else if (version <= 3) {
    // sizes at 9 and 10, flags, then the base, extension, end-of-file and
    // root header addresses
    sizes.address = buf[9];
    sizes.length = buf[10];
    addresses = 12;
    root_at = addresses + 3 * sizes.address;
  } else {
    return;
  }
  if (sizes.address < 2 || sizes.address > 8 || !bytes.read(addresses, sizes.address, &buf)) return;
  sizes.base = decode(buf.data(), sizes.address);
  if (sizes.length < 2 || sizes.length > 8 || !bytes.read(root_at, sizes.address, &buf)) return;
  const uint64_t root = decode(buf.data(), sizes.address);
  if (undefined(root, sizes.address) || sizes.base > bytes.size() || root > bytes.size() - sizes.base) return;
  check_object_header(bytes, sizes, sizes.base + root, path, "/");
}

void check_child_object_header(hid_t loc, const std::string& name) {
  H5L_info_t link;
  if (H5Lget_info(loc, name.c_str(), &link, H5P_DEFAULT) < 0) {
    H5Eclear2(H5E_DEFAULT);
    return;  // the open that follows reports it
  }
  if (link.type != H5L_TYPE_HARD) return;
  FormatSizes sizes;
  const hid_t file = H5Iget_file_id(loc);
  if (file >= 0) {
    sizes = format_sizes(file);
    H5Fclose(file);
  }
  const ssize_t n = H5Fget_name(loc, nullptr, 0);
  if (n <= 0) return;
  std::string path(static_cast<size_t>(n), '\0');
  H5Fget_name(loc, path.data(), path.size() + 1);
  FileBytes bytes(path);
  if (!bytes.ok() || sizes.address < 2 || sizes.address > 8 || sizes.length < 2 || sizes.length > 8) return;
  if (link.u.address > bytes.size() || sizes.base > bytes.size() - link.u.address) return;
  check_object_header(bytes, sizes, sizes.base + link.u.address, path, name);
}

}  // namespace ig::h5
