#pragma once
// Size and CRC-32 of a file, recorded in the JSON metadata beside a large
// binary (checkpoint weights) and checked before the binary is parsed, so
// a truncated or corrupted file is a one-line error rather than a crash
// inside the parser. Used by policy and `clip train` checkpoints.
#include <cstdint>
#include <string>

namespace ig {

struct FileDigest {
  int64_t bytes = 0;
  uint32_t crc = 0;  // zlib's CRC-32
};

// zlib's CRC-32 of bytes in memory (a short, stable digest of a text).
uint32_t bytes_crc32(const std::string& bytes);
// bytes_crc32 as eight lower-case hex digits, the form labels and metadata show.
std::string bytes_crc32_hex(const std::string& bytes);

// Throws "PATH: FIELD: cannot be opened".
FileDigest file_digest(const std::string& path, const std::string& field);

// Throws "PATH: FIELD: truncated or altered: N bytes, RECORDED_BY says M" or
// "PATH: FIELD: corrupted: its CRC-32 differs from RECORDED_BY's" when the
// file is not what `recorded` says.
void check_file_digest(const std::string& path, const std::string& field, const FileDigest& recorded,
                       const std::string& recorded_by);

}  // namespace ig
