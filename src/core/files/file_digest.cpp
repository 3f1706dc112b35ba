#include "core/files/file_digest.h"

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "core/error.h"

namespace ig {

uint32_t bytes_crc32(const std::string& bytes) {
  return static_cast<uint32_t>(
      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

std::string bytes_crc32_hex(const std::string& bytes) {
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", bytes_crc32(bytes));
  return hex;
}

FileDigest file_digest(const std::string& path, const std::string& field) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(path, field, "cannot be opened");
  FileDigest d;
  uLong crc = crc32(0L, Z_NULL, 0);
  std::vector<char> buf(1 << 20);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = f.gcount();
    if (n <= 0) break;
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buf.data()), static_cast<uInt>(n));
    d.bytes += n;
  }
  d.crc = static_cast<uint32_t>(crc);
  return d;
}

void check_file_digest(const std::string& path, const std::string& field, const FileDigest& recorded,
                       const std::string& recorded_by) {
  const FileDigest d = file_digest(path, field);
  if (d.bytes != recorded.bytes)
    fail(path, field, "truncated or altered: " + std::to_string(d.bytes) + " bytes, " + recorded_by + " says " +
                          std::to_string(recorded.bytes));
  if (d.crc != recorded.crc) fail(path, field, "corrupted: its CRC-32 differs from " + recorded_by + "'s");
}

}  // namespace ig
