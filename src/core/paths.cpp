#include "core/paths.h"

#include <cstdlib>
#include <filesystem>

#ifndef IG_DATA_DIR
#error "IG_DATA_DIR must be defined by CMake"
#endif

namespace ig {

std::string data_dir() {
  if (const char* e = std::getenv("INFOGROUND_DATA"); e && *e) return e;
  return IG_DATA_DIR;
}

std::string data_path(const std::string& relative) { return data_dir() + "/" + relative; }

std::string hidden_beside(const std::string& target, const std::string& suffix) {
  const std::filesystem::path p(target);
  return (p.parent_path() / ("." + p.filename().string() + suffix)).string();
}

}  // namespace ig
