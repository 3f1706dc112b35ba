#pragma once
// The readers under fuzz take file paths (that is how outside bytes reach
// them), so each harness writes its input to a file in /dev/shm (memory,
// not disk) and calls the reader on it. Only ig::Error and the reader's own
// documented error types are allowed out; anything else (a crash, a
// sanitizer report, another exception) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace ig::fuzz {

inline std::string shm_path(const std::string& name) {
  return "/dev/shm/ig_fuzz_" + name + "_" + std::to_string(getpid());
}

inline void write_bytes(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// Splits an input into two files' bytes at the last "\n--IGSPLIT--\n" (a
// demo .h5 and its .json); without the marker everything is the first part.
inline std::pair<std::string, std::string> split_two(const uint8_t* data, size_t size) {
  const std::string s(reinterpret_cast<const char*>(data), size);
  const std::string marker = "\n--IGSPLIT--\n";
  const size_t at = s.rfind(marker);
  if (at == std::string::npos) return {s, ""};
  return {s.substr(0, at), s.substr(at + marker.size())};
}

}  // namespace ig::fuzz
