#pragma once
// A fresh scratch directory for a test, under the build tree.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace ig::test {

// A directory under the build tree, emptied on construction and removed on
// destruction.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) {
    path = std::filesystem::path(IG_BINARY_DIR) / "test_tmp" / (name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
  int64_t count_files() const {
    int64_t n = 0;
    for (auto& e : std::filesystem::directory_iterator(path)) n += e.is_regular_file();
    return n;
  }
};

}  // namespace ig::test
