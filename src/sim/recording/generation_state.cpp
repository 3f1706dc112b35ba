#include "sim/recording/generation_state.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/json_file.h"
#include "core/paths.h"
#include "data/demo_file.h"

namespace fs = std::filesystem;

namespace ig::sim {

GenerationState::GenerationState(const std::string& output_h5, const nlohmann::json& job) {
  dir_ = hidden_beside(output_h5, ".resume");
  const std::string job_path = (fs::path(dir_) / "job.json").string();
  std::error_code ec;
  bool same_job = false;
  if (fs::exists(job_path, ec)) {
    try {
      same_job = read_json(job_path) == job;
    } catch (const Error&) {
      same_job = false;
    }
  }
  if (!same_job) {
    fs::remove_all(dir_, ec);
    ensure_writable_dir(dir_);
    write_json_atomic(job_path, job);
    return;
  }
  // Parts by first attempt; keep the run that starts at 0 and is contiguous.
  std::map<int64_t, std::string> found;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    long long k0 = -1;
    char tail[8] = {};
    if (std::sscanf(name.c_str(), "part_%lld.%3s", &k0, tail) == 2 && std::string(tail) == "h5" && k0 >= 0)
      found[k0] = e.path().string();
  }
  int64_t next = 0;
  for (const auto& [k0, path] : found) {
    if (k0 != next) break;
    try {
      const DemoReader r(path);
      const auto& a = r.meta().at("attempts");
      GenerationPart p{path, a.at("first").get<int64_t>(), a.at("end").get<int64_t>(), r.size()};
      if (p.first_attempt != k0 || p.end_attempt <= k0) break;
      parts_.push_back(p);
      next = p.end_attempt;
    } catch (const std::exception&) {
      break;  // unreadable: redo from here (parts are atomic, so this is not expected)
    }
  }
  // Anything past the contiguous run is stale.
  for (const auto& [k0, path] : found)
    if (k0 >= next) {
      fs::remove(path, ec);
      fs::remove(demo_json_path(path), ec);
    }
}

int64_t GenerationState::episodes() const {
  int64_t n = 0;
  for (const auto& p : parts_) n += p.episodes;
  return n;
}

std::string GenerationState::part_path(int64_t first_attempt) const {
  char name[40];
  std::snprintf(name, sizeof name, "part_%09lld.h5", static_cast<long long>(first_attempt));
  return (fs::path(dir_) / name).string();
}

void GenerationState::remove() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace ig::sim
