#include "data/hdf5/object_header_check.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/error.h"
#include "data/hdf5/global_heap_check.h"

namespace ig::h5 {

namespace fs = std::filesystem;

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

// A demo file asks for thousands of child checks (every object of every
// trajectory): the last file's bytes and sizes are kept while its path,
// size and modification time stay the same (opening them each time cost
// 35 % of `demos info` on 500 demos). File times are coarse (a clock tick),
// so a file rewritten in place at once could look the same: every open
// through check_root_object_header starts afresh.
struct Last {
  std::string path;
  std::uintmax_t size = 0;
  fs::file_time_type time;
  std::unique_ptr<FileBytes> bytes;
  FormatSizes sizes;
};
Last& last_file() {
  thread_local Last last;
  return last;
}

bool fits(const FileBytes& bytes, uint64_t start, uint64_t size) {
  return start <= bytes.size() && size <= bytes.size() - start;
}

uint64_t pad8(uint64_t n) { return (n + 7) / 8 * 8; }

// Elements of a dataspace message: version 1 (version, rank, flags, 5
// reserved, then the sizes) or 2 (version, rank, flags, type: 0 scalar,
// 1 simple, 2 null, then the sizes). False where it cannot be read.
bool dataspace_elements(const unsigned char* d, uint64_t n, size_t length, uint64_t* count) {
  if (n < 4 || (d[0] != 1 && d[0] != 2)) return false;
  const unsigned rank = d[1];
  const uint64_t dims = d[0] == 1 ? 8 : 4;
  if (d[0] == 2 && d[3] == 2) return *count = 0, true;
  if (dims + rank * length > n) return false;
  *count = 1;
  for (unsigned r = 0; r < rank; ++r) {
    const uint64_t e = decode(d + dims + r * length, length);
    if (e != 0 && *count > (uint64_t{1} << 32) / e) return false;  // left to libhdf5
    *count *= e;
  }
  return true;
}

constexpr uint16_t kDataspaceMessage = 0x01;
constexpr uint16_t kDatatypeMessage = 0x03;
constexpr uint16_t kLayoutMessage = 0x08;
constexpr unsigned kSharedMessageFlag = 0x02;
constexpr unsigned kMaxTypeDepth = 16;  // a deeper nesting is refused (none is written by anything we know)

// Where a datatype description at t ends, within its n bytes; 0, with
// *why, where it does not fit in them. libhdf5 1.10 decodes one
// (H5O_dtype_decode_helper: class and version, 3 bytes of class bit
// fields, the size (4), the class's properties) by what it claims alone:
// member names are strdup'ed, enumeration values memcpy'd, nested types
// decoded, none bounded by the message (fuzz_scores: an enumeration
// claiming 511 members in a 20-byte description, its names strdup'ed off
// the chunk). Classes and versions libhdf5 refuses itself end at byte 8.
uint64_t datatype_end(const unsigned char* t, uint64_t n, unsigned depth, std::string* why) {
  if (n < 8) return *why = "a datatype cut off after " + std::to_string(n) + " bytes", 0;
  if (depth > kMaxTypeDepth) return *why = "datatypes nested more than " + std::to_string(kMaxTypeDepth) + " deep", 0;
  const unsigned type_class = t[0] & 0x0f, version = t[0] >> 4;
  const uint64_t members = decode(t + 1, 2);
  uint64_t p = 8;
  const auto take = [&](uint64_t k, const char* what) {
    if (k <= n - p) return p += k, true;
    *why = std::string(what) + " at byte " + std::to_string(p) + " runs past the datatype's " + std::to_string(n) +
           " bytes";
    return false;
  };
  // a name: NUL-terminated, padded to 8 bytes before version 3
  const auto name = [&](uint64_t i) {
    const std::string what = "the name of member " + std::to_string(i) + " of " + std::to_string(members);
    const void* nul = p < n ? std::memchr(t + p, 0, n - p) : nullptr;
    if (!nul) {
      *why = what + " at byte " + std::to_string(p) + " has no end inside the datatype's " + std::to_string(n) +
             " bytes";
      return false;
    }
    const uint64_t bytes = static_cast<const unsigned char*>(nul) - (t + p) + 1;
    return take(version < 3 ? pad8(bytes) : bytes, what.c_str());
  };
  const auto nested = [&](uint64_t* size) {
    const uint64_t end = datatype_end(t + p, n - p, depth + 1, why);
    if (end == 0) return false;
    if (size) *size = decode(t + p + 4, 4);
    return p += end, true;
  };
  if (version < 1 || version > 3) return p;
  switch (type_class) {
    case 0: case 4: return take(4, "a bit offset and precision") ? p : 0;  // fixed point, bit field
    case 1: return take(12, "a floating-point layout") ? p : 0;
    case 2: return take(2, "a precision") ? p : 0;  // time
    case 3: case 7: return p;                       // string, reference
    case 5: return take(t[1], "an opaque tag") ? p : 0;
    case 6: {  // compound: per member its name, offset (v1: then 28 bytes of dimensions), type
      const uint64_t size = decode(t + 4, 4);
      uint64_t offset_bytes = 1;
      for (uint64_t s = size; s > 0xff; s >>= 8) ++offset_bytes;
      for (uint64_t i = 0; i < members; ++i)
        if (!name(i) || !take(version == 1 ? 32 : version == 2 ? 4 : offset_bytes, "a member offset") || !nested(nullptr))
          return 0;
      return p;
    }
    case 8: {  // enumeration: its base type, the names, then members x the base's size of values
      uint64_t base = 0;
      if (!nested(&base)) return 0;
      for (uint64_t i = 0; i < members; ++i)
        if (!name(i)) return 0;
      if (base != 0 && members > (n - p) / base)
        return *why = std::to_string(members) + " values of " + std::to_string(base) + " bytes run past the datatype's " +
                      std::to_string(n) + " bytes",
               0;
      return p + members * base;
    }
    case 9: return nested(nullptr) ? p : 0;  // variable length: its base type
    case 10: {                               // array: rank, (3 reserved), sizes, (permutation), base type
      if (!take(1, "an array's rank")) return 0;
      const unsigned rank = t[p - 1];
      if (rank > 32) return p;  // libhdf5 refuses it
      return take(version < 3 ? 3 + 8 * rank : 4 * rank, "an array's dimensions") && nested(nullptr) ? p : 0;
    }
    default: return p;
  }
}

}  // namespace

bool for_each_message(FileBytes& bytes, const FormatSizes& sizes, uint64_t header, const std::string& path,
                      const std::string& field, const std::function<bool(const HeaderMessage&)>& visit) {
  std::vector<unsigned char> buf;
  if (!bytes.read(header, 6, &buf)) return false;
  // Version 1 prefix: version 1, reserved, message count (2), reference
  // count (4), the first chunk's size (4), padding to 16. Version 2:
  // "OHDR", version 2, flags, optional times (16) and attribute phase
  // change values (4), the first chunk's size in 1, 2, 4 or 8 bytes (flags
  // bits 0-1: the bytes of messages that follow, a 4-byte checksum after
  // them); a continuation block is "OCHK", messages, a checksum.
  const bool v1 = buf[0] == 1;
  if (!v1 && !(std::equal(buf.begin(), buf.begin() + 4, "OHDR") && buf[4] == 2)) return false;
  const unsigned flags = v1 ? 0 : buf[5];
  uint64_t first = 0, first_size = 0;
  if (v1) {
    if (!bytes.read(header, 16, &buf)) return false;
    first = header + 16;
    first_size = decode(&buf[8], 4);
  } else {
    const uint64_t width = uint64_t{1} << (flags & 3);
    const uint64_t size_at = header + 6 + ((flags & 0x20) ? 16 : 0) + ((flags & 0x10) ? 4 : 0);
    if (!bytes.read(size_at, width, &buf)) return false;
    first = size_at + width;
    first_size = decode(buf.data(), width);
    if (!fits(bytes, first, first_size)) past_end(path, field, header, first, first_size, bytes.size());
  }
  // a message: v1 type (2), data size (2), flags (1), reserved (3); v2
  // type (1), data size (2), flags (1), creation order (2) if the header
  // tracks it (flags bit 2); then the data
  const uint64_t head = v1 ? 8 : 4 + ((flags & 0x04) ? 2 : 0);
  std::vector<std::pair<uint64_t, uint64_t>> chunks = {{first, first_size}};
  for (size_t c = 0; c < chunks.size() && c < kMaxChunks; ++c) {
    const auto [start, size] = chunks[c];
    if (!fits(bytes, start, size)) past_end(path, field, header, start, size, bytes.size());
    if (size > kMaxChunk || !bytes.read(start, size, &buf)) return true;
    for (uint64_t p = 0; p + head <= size;) {
      HeaderMessage m;
      m.type = static_cast<uint16_t>(decode(&buf[p], v1 ? 2 : 1));
      m.size = decode(&buf[p + (v1 ? 2 : 1)], 2);
      m.flags = buf[p + (v1 ? 4 : 3)];
      if (m.size > size - p - head) break;  // libhdf5 reports a message past its chunk
      m.at = start + p;
      m.data = &buf[p + head];
      if (!visit(m)) return true;
      if (m.type == kContinuationMessage) {
        // libhdf5 decodes the chunk's address and length whatever the
        // message's size says, from the bytes after it (fuzz_demo_h5: a
        // size-0 continuation, then a 171 GB chunk allocated)
        if (m.size < sizes.address + sizes.length)
          fail(path, field,
               "corrupt object header at byte " + std::to_string(header) + ": the continuation message at byte " +
                   std::to_string(m.at) + " has " + std::to_string(m.size) + " bytes of data, not " +
                   std::to_string(sizes.address + sizes.length));
        const uint64_t at = decode(m.data, sizes.address), length = decode(m.data + sizes.address, sizes.length);
        // An undefined address passes libhdf5's end-of-allocation check
        // (undefined compares as not past it) and the chunk's length is
        // then allocated (fuzz_scores, Run 7: 2^64 - 1 bytes)
        if (undefined(at, sizes.address))
          fail(path, field,
               "corrupt object header at byte " + std::to_string(header) + ": the continuation message at byte " +
                   std::to_string(m.at) + " gives the undefined address for its chunk of " + std::to_string(length) +
                   " bytes");
        if (v1) {
          chunks.push_back({sizes.base + at, length});
        } else if (!fits(bytes, sizes.base + at, length)) {  // "OCHK", messages, checksum
          past_end(path, field, header, sizes.base + at, length, bytes.size());
        } else if (length >= 8) {
          chunks.push_back({sizes.base + at + 4, length - 8});
        }
      }
      p += head + m.size;
    }
  }
  return true;
}

void check_object_header(FileBytes& bytes, const FormatSizes& sizes, uint64_t header, const std::string& path,
                         const std::string& field) {
  // a dataset's elements and their size, and its compact data's size
  uint64_t elements = 0, value = 0, compact = 0, layout = 0;
  bool has_space = false;
  for_each_message(bytes, sizes, header, path, field, [&](const HeaderMessage& m) {
    // a dataset's (or committed datatype's) own datatype; a shared one is
    // a reference to where it is
    const bool own = !(m.flags & kSharedMessageFlag);
    if (m.type == kDatatypeMessage && own) {
      std::string why;
      if (datatype_end(m.data, m.size, 0, &why) == 0)
        fail(path, field, "corrupt datatype message at byte " + std::to_string(m.at) + ": " + why);
      value = decode(m.data + 4, 4);
    }
    if (m.type == kDataspaceMessage && own) has_space = dataspace_elements(m.data, m.size, sizes.length, &elements);
    // A layout message for compact data (class 0): versions 3-4: version,
    // class, the data's size (2), the data; versions 1-2: version, rank,
    // class, 5 reserved, rank x 4 bytes of dimensions, the size (4), the
    // data. libhdf5 copies the data out by the size, unchecked.
    if (m.type == kLayoutMessage && m.size >= 3) {
      const unsigned version = m.data[0];
      const bool v3 = version == 3 || version == 4, v1 = version == 1 || version == 2;
      if ((v3 && m.data[1] == 0) || (v1 && m.data[2] == 0)) {
        const uint64_t at_size = v3 ? 2 : 8 + 4 * uint64_t{m.data[1]}, width = v3 ? 2 : 4;
        const std::string where = "corrupt layout message at byte " + std::to_string(m.at) + ": its compact data";
        const std::string past = " runs past its " + std::to_string(m.size) + " bytes";
        if (at_size + width > m.size) fail(path, field, where + "'s size" + past);
        compact = decode(m.data + at_size, width);
        if (compact > m.size - at_size - width)
          fail(path, field, where + " of " + std::to_string(compact) + " bytes" + past);
        layout = m.at;
      }
    }
    return true;
  });
  // libhdf5 reads a compact dataset's values out of its compact data
  // without comparing their sizes (fuzz_scores, Run 7: 18 int32 values
  // read out of 0 bytes, through a null pointer)
  if (layout != 0 && has_space && value != 0 && elements > compact / value)
    fail(path, field,
         "corrupt layout message at byte " + std::to_string(layout) + ": compact data of " + std::to_string(compact) +
             " bytes for " + std::to_string(elements) + " values of " + std::to_string(value) + " bytes");
}

void check_root_object_header(const std::string& path) {
  last_file() = Last{};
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
  // Addresses are relative to the superblock's own position (byte 0
  // here): libhdf5 replaces a stored base address that differs by it
  // (H5F__super_read), so reading by the stored one checked the wrong
  // bytes (fuzz_demo_h5: base 179, the root's continuation of 4 GiB
  // unchecked).
  if (sizes.address < 2 || sizes.address > 8 || sizes.length < 2 || sizes.length > 8) return;
  sizes.base = 0;
  if (version <= 1 && bytes.read(addresses + 3 * sizes.address, sizes.address, &buf)) {
    // The driver information block (version 0 superblocks): version,
    // 3 reserved, the information's size (4), the driver's name (8), the
    // information; libhdf5 grows the superblock's cache entry to that size
    // before reading it (fuzz_demo_h5: 4,261,412,184 bytes).
    const uint64_t driver = decode(buf.data(), sizes.address);
    if (!undefined(driver, sizes.address) && sizes.base <= bytes.size() && driver <= bytes.size() - sizes.base &&
        bytes.read(sizes.base + driver, 8, &buf) && !fits(bytes, sizes.base + driver + 16, decode(&buf[4], 4)))
      fail(path, "/",
           "corrupt superblock: the driver information block at byte " + std::to_string(sizes.base + driver) +
               " claims " + std::to_string(decode(&buf[4], 4)) + " bytes, past the end of the file (" +
               std::to_string(bytes.size()) + " bytes)");
  }
  if (!bytes.read(root_at, sizes.address, &buf)) return;
  const uint64_t root = decode(buf.data(), sizes.address);
  if (undefined(root, sizes.address) || sizes.base > bytes.size() || root > bytes.size() - sizes.base) return;
  check_object_header(bytes, sizes, sizes.base + root, path, "/");
}

namespace {

// The bytes and format sizes of the file `loc` is in (kept as last_file());
// null where they cannot be read or the sizes are not ones libhdf5 takes.
const Last* file_of(hid_t loc) {
  const ssize_t n = H5Fget_name(loc, nullptr, 0);
  if (n <= 0) return nullptr;
  std::string path(static_cast<size_t>(n), '\0');
  H5Fget_name(loc, path.data(), path.size() + 1);
  Last& last = last_file();
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return nullptr;
  const fs::file_time_type time = fs::last_write_time(path, ec);
  if (ec) return nullptr;
  if (!last.bytes || last.path != path || last.size != size || last.time != time) {
    last.path = path;
    last.size = size;
    last.time = time;
    last.bytes = std::make_unique<FileBytes>(path);
    last.sizes = FormatSizes{};
    const hid_t file = H5Iget_file_id(loc);
    if (file >= 0) {
      last.sizes = format_sizes(file);
      H5Fclose(file);
    }
  }
  const FormatSizes& sizes = last.sizes;
  if (!last.bytes->ok() || sizes.address < 2 || sizes.address > 8 || sizes.length < 2 || sizes.length > 8)
    return nullptr;
  return &last;
}

}  // namespace

void check_child_object_header(hid_t loc, const std::string& name) {
  H5L_info_t link;
  if (H5Lget_info(loc, name.c_str(), &link, H5P_DEFAULT) < 0) {
    H5Eclear2(H5E_DEFAULT);
    return;  // the open that follows reports it
  }
  if (link.type != H5L_TYPE_HARD) return;
  const Last* file = file_of(loc);
  if (!file) return;
  FileBytes& bytes = *file->bytes;
  const FormatSizes& sizes = file->sizes;
  if (link.u.address > bytes.size() || sizes.base > bytes.size() - link.u.address) return;
  check_object_header(bytes, sizes, sizes.base + link.u.address, file->path, name);
}

}  // namespace ig::h5

namespace ig::h5 {

namespace {

constexpr uint16_t kAttributeMessage = 0x0C;
constexpr unsigned kVariableLengthClass = 9;

}  // namespace

void check_attributes(hid_t owner, const std::string& path) {
  // Where libhdf5 cannot say where the header is (it fails to classify
  // an object without a group's, dataset's or datatype's messages), it
  // still decodes the header's attribute messages on a lookup: no check,
  // no lookup (fuzz_scores, Run 7: a root of zeroed messages and an
  // attribute name strdup'ed past its chunk).
  H5O_info_t info;
  if (H5Oget_info2(owner, &info, H5O_INFO_BASIC) < 0) {
    H5Eclear2(H5E_DEFAULT);
    fail(path, "attributes", "cannot read the object header that holds them (not a group, dataset or datatype?)");
  }
  const Last* file = file_of(owner);
  if (!file) return;
  FileBytes& bytes = *file->bytes;
  const FormatSizes& sizes = file->sizes;
  for_each_message(bytes, sizes, sizes.base + info.addr, path, "attributes", [&](const HeaderMessage& m) {
    // An attribute message: version 1-3, flags (2, 3: bit 0 a shared
    // datatype), the sizes of the name (with its NUL), datatype and
    // dataspace (2 each), version 3 an encoding byte; then the three, each
    // padded to 8 bytes in version 1; then the data.
    const unsigned char* d = m.data;
    if (m.type != kAttributeMessage || m.size < 8 || d[0] < 1 || d[0] > 3) return true;  // libhdf5 refuses the version
    const uint64_t name_size = decode(d + 2, 2), type_size = decode(d + 4, 2), space_size = decode(d + 6, 2);
    const uint64_t at_name = d[0] == 3 ? 9 : 8;
    auto padded = [&](uint64_t n) { return d[0] == 1 ? pad8(n) : n; };
    const uint64_t at_type = at_name + padded(name_size), at_space = at_type + padded(type_size),
                   at_data = at_space + padded(space_size);
    // libhdf5 copies the three out of the message by these sizes without
    // checking them against it (a heap read overflow, found by fuzz_scores)
    if (at_data > m.size || name_size == 0)
      fail(path, "attributes",
           "corrupt attribute message at byte " + std::to_string(m.at) + ": its name, datatype and dataspace take " +
               std::to_string(at_data) + " bytes of its " + std::to_string(m.size));
    const size_t name_length = strnlen(reinterpret_cast<const char*>(d + at_name), name_size);
    // libhdf5 strdups the name, then compares its length with the stated
    // size: a name without its NUL inside the message is read past it
    // (fuzz_scores, Run 7: off the end of an 88-byte chunk)
    if (name_length + 1 != name_size)
      fail(path, "attributes",
           "corrupt attribute message at byte " + std::to_string(m.at) + ": its name of " + std::to_string(name_size) +
               " bytes (with its NUL) " +
               (name_length == name_size ? "has no NUL" : "ends after " + std::to_string(name_length) + " bytes"));
    const std::string field =
        "attribute " + std::string(reinterpret_cast<const char*>(d + at_name), name_length);
    if (d[0] > 1 && (d[1] & 1)) return true;  // a shared datatype: a reference to one, checked where it is
    // libhdf5 decodes the datatype before the dataspace
    std::string why;
    if (datatype_end(d + at_type, padded(type_size), 0, &why) == 0)
      fail(path, field, "corrupt attribute message at byte " + std::to_string(m.at) + ": " + why);
    uint64_t count = 0;
    if (!dataspace_elements(d + at_space, space_size, sizes.length, &count)) return true;  // libhdf5 refuses it
    // A fixed-point or floating-point type's bits (bit offset and
    // precision, 2 bytes each at its bytes 8-11) must lie inside its size:
    // libhdf5 converts by them, reading past the value otherwise
    // (fuzz_scores: SIGBUS in H5T__bit_copy).
    const unsigned type_class = d[at_type] & 0x0f;
    if ((type_class == 0 || type_class == 1) && type_size >= 12) {
      const uint64_t value_bytes = decode(d + at_type + 4, 4), offset = decode(d + at_type + 8, 2),
                     precision = decode(d + at_type + 10, 2);
      if (precision == 0 || offset + precision > 8 * value_bytes)
        fail(path, field,
             "corrupt attribute message at byte " + std::to_string(m.at) + ": a " + std::to_string(value_bytes) +
                 "-byte number with " + std::to_string(precision) + " bits from bit " + std::to_string(offset));
    }
    // The data: count values of the datatype's size (its bytes 4-7; a
    // variable-length value is stored as its length, heap address and
    // index), copied out of the message as unchecked (fuzz_scores: a
    // 12-byte integer in 8 bytes of data).
    const bool variable = (d[at_type] & 0x0f) == kVariableLengthClass;
    const uint64_t value = decode(d + at_type + 4, 4);
    // libhdf5 sizes the attribute's buffer by the stated size but copies
    // a variable-length value's stored form (length, heap address, index)
    // out of it (fuzz_scores, Run 7: 16 bytes read out of 9)
    if (variable && value != 8 + sizes.address)
      fail(path, field,
           "corrupt attribute message at byte " + std::to_string(m.at) + ": a variable-length datatype of " +
               std::to_string(value) + " bytes, not " + std::to_string(8 + sizes.address));
    if (value != 0 && count > (m.size - at_data) / value)
      fail(path, field,
           "corrupt attribute message at byte " + std::to_string(m.at) + ": " + std::to_string(count) + " values of " +
               std::to_string(value) + " bytes do not fit in its " + std::to_string(m.size - at_data) + " bytes of data");
    if (!variable) return true;
    // A variable-length datatype (class, bit fields, size: 8 bytes; then
    // its base type's, whose size is at its byte 4): libhdf5 allocates
    // length x base size per value. Each value: its length (4), the global
    // heap collection's address, the object's index (4).
    const uint64_t base = type_size >= 16 ? decode(d + at_type + 12, 4) : 1;
    const uint64_t step = 8 + sizes.address;
    for (uint64_t e = 0; e < count && at_data + (e + 1) * step <= m.size; ++e) {
      const unsigned char* v = d + at_data + e * step;
      const uint64_t length = decode(v, 4), heap = decode(v + 4, sizes.address),
                     index = decode(v + 4 + sizes.address, 4);
      if (length > 0 && (base == 0 || base > bytes.size() / length))
        fail(path, field,
             "corrupt attribute message at byte " + std::to_string(m.at) + ": a variable-length value of " +
                 std::to_string(length) + " x " + std::to_string(base) + " bytes, more than the whole file (" +
                 std::to_string(bytes.size()) + " bytes)");
      // libhdf5 reads the object where the heap address is not 0 (0 is a
      // null value) and the length is not 0
      if (length > 0 && heap != 0) check_global_heap_object(bytes, sizes, heap, index, length * base, path, field);
    }
    return true;
  });
}

}  // namespace ig::h5
