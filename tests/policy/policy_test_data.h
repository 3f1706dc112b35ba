#pragma once
// Real inputs for the policy tests, made once per test program: a few
// PickCube demonstrations from the scripted experts (sim) and their oracle
// keys (the concept spec's events, ground/baselines/baselines.h), under the build tree.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ground/baselines/baselines.h"
#include "ground/keys_file.h"
#include "sim/recording/demo_generation.h"

namespace ig::test {

struct PolicyTestData {
  std::string dir, demos, keys, concepts;
};

inline const PolicyTestData& policy_test_data() {
  static const PolicyTestData d = [] {
    PolicyTestData t;
    // ctest runs every test case as its own process: the first one of this
    // build of this program makes the data, under a lock, and the others
    // reuse it (same options, same file).
    const auto exe = std::filesystem::read_symlink("/proc/self/exe");
    const auto stamp = std::filesystem::last_write_time(exe).time_since_epoch().count();
    t.dir = (std::filesystem::path(IG_BINARY_DIR) / "test_tmp" /
             ("policy_data_" + exe.filename().string() + "_" + std::to_string(stamp)))
                .string();
    std::filesystem::create_directories(t.dir);
    const int lock = open((t.dir + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
    flock(lock, LOCK_EX);
    t.concepts = std::string(IG_SOURCE_DIR) + "/concepts/PickCube.json";
    t.keys = t.dir + "/keys_oracle.json";
    // Reused across test programs and runs: the same options give the same file.
    const std::string marker = t.dir + "/done";
    if (!std::filesystem::exists(marker)) {
      sim::GenerationOptions g;
      g.task = "PickCube";
      g.num = 6;
      g.seed = 0;
      g.workers = 2;
      g.out_dir = t.dir;
      const auto r = sim::generate_demos(g);
      const auto in = load_grounding_input(r.h5_path, t.concepts, "");
      write_keys(t.keys, run_baseline("oracle", in));
      std::ofstream(marker) << r.h5_path;
    }
    std::ifstream(marker) >> t.demos;
    flock(lock, LOCK_UN);
    close(lock);
    return t;
  }();
  return d;
}

}  // namespace ig::test
