#include "core/files/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/paths.h"

namespace fs = std::filesystem;

namespace ig {

void ensure_writable_dir(const std::string& dir) {
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  const std::string d = dir.empty() ? "." : dir;
  if (!fs::is_directory(d)) fail(d, "", "cannot create output directory");
  if (access(d.c_str(), W_OK) != 0) fail(d, "", "output directory is not writable");
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  fs::path p(target_);
  const std::string dir = p.parent_path().string();
  const std::string d = dir.empty() ? "." : dir;
  if (!fs::is_directory(d)) fail(target_, "", "output directory " + d + " does not exist");
  if (access(d.c_str(), W_OK) != 0) fail(target_, "", "output directory " + d + " is not writable");
  temp_ = hidden_beside(target_, ".tmp." + std::to_string(getpid()));
  remove_ = std::make_unique<RemoveOnInterrupt>(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    fail(target_, "", std::string("cannot move finished file into place: ") + std::strerror(errno));
  committed_ = true;
  remove_.reset();
}

void write_text_atomic(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  {
    std::ofstream out(f.temp_path(), std::ios::binary);
    out << text;
    out.flush();
    if (!out) fail(path, "", "write failed");
  }
  f.commit();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace ig
