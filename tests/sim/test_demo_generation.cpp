// demos generate's engine (src/sim/recording/demo_generation.h): option checks, the
// seed schedule, determinism across worker counts, stored statistics.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "data/demo_file.h"
#include "sim/recording/demo_generation.h"
#include "sim/experts/expert.h"
#include "../support/error_of.h"
#include "../support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

using ig::test::error_of;

using ig::test::TempDir;

std::string bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(DemoGeneration, ScheduleCyclesStylesOverConsecutiveSeeds) {
  ig::sim::GenerationOptions opt;
  opt.task = "PickCube";
  opt.seed = 40;
  const auto styles = ig::sim::expert_styles("PickCube");
  ASSERT_GE(styles.size(), 3u);
  const auto s = ig::sim::seed_schedule(opt);
  for (int64_t k = 0; k < 7; ++k) {
    EXPECT_EQ(s.seed_at(k), 40u + k);
    EXPECT_EQ(s.style_at(k), styles[k % styles.size()]);
  }
  opt.style = styles[1];
  EXPECT_EQ(ig::sim::seed_schedule(opt).style_at(5), styles[1]);
}

TEST(DemoGeneration, BadOptionsFailBeforeAnyOutput) {
  TempDir dir("bad");
  auto with = [&](auto change) {
    ig::sim::GenerationOptions o;
    o.task = "PickCube";
    o.num = 2;
    o.out_dir = (dir.path / "out").string();
    change(o);
    return error_of([&] { ig::sim::generate_demos(o); });
  };
  EXPECT_NE(with([](auto& o) { o.task = "FlipPancake"; }).find("--task: unknown task 'FlipPancake'"), std::string::npos);
  EXPECT_NE(with([](auto& o) { o.num = 0; }).find("--num"), std::string::npos);
  EXPECT_NE(with([](auto& o) { o.num = -4; }).find("--num"), std::string::npos);
  EXPECT_NE(with([](auto& o) { o.workers = 0; }).find("--workers"), std::string::npos);
  EXPECT_NE(with([](auto& o) { o.style = "sloppy"; }).find("--style: unknown style 'sloppy'"), std::string::npos);
  EXPECT_NE(with([](auto& o) { o.out_dir = "/etc/hostname/demos"; }).find("/etc/hostname/demos"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path / "out"));
}

TEST(DemoGeneration, SameFileForAnyWorkerCount) {
  TempDir dir("workers");
  ig::sim::GenerationOptions o;
  o.task = "PickCube";
  o.num = 4;
  o.seed = 11;
  o.workers = 1;
  o.out_dir = (dir.path / "w1").string();
  const auto r1 = ig::sim::generate_demos(o);
  o.workers = 2;
  o.out_dir = (dir.path / "w2").string();
  const auto r2 = ig::sim::generate_demos(o);
  EXPECT_EQ(fs::path(r1.h5_path).filename(), "trajectory.state.pd_joint_delta_pos.h5");
  EXPECT_EQ(bytes(r1.h5_path), bytes(r2.h5_path));
  EXPECT_EQ(bytes(ig::demo_json_path(r1.h5_path)), bytes(ig::demo_json_path(r2.h5_path)));
  EXPECT_EQ(r1.attempts, r2.attempts);

  ig::DemoReader r(r1.h5_path);
  ASSERT_EQ(r.size(), 4);
  const auto schedule = ig::sim::seed_schedule(o);
  const auto& gen = r.meta()["generation"];
  EXPECT_EQ(gen["seeds_tried"], r1.attempts);
  int64_t tried = 0, succeeded = 0;
  for (const auto& [name, st] : gen["styles"].items()) tried += st["tried"].get<int64_t>(), succeeded += st["succeeded"].get<int64_t>();
  EXPECT_EQ(tried, r1.attempts);
  EXPECT_EQ(succeeded, 4);
  int64_t last_seed = -1;
  for (int64_t i = 0; i < r.size(); ++i) {
    const ig::Episode e = r.read(i);
    EXPECT_EQ(e.episode_id, i);
    EXPECT_GT(e.episode_seed, last_seed);  // seed order
    last_seed = e.episode_seed;
    EXPECT_EQ(e.style, schedule.style_at(e.episode_seed - 11));
    EXPECT_EQ(e.success.back(), 1);
    EXPECT_EQ(e.phase.size(), static_cast<size_t>(e.length()));
    EXPECT_TRUE(e.flags.count("success"));
  }
  EXPECT_EQ(r.env_info()["expert_phases"], ig::sim::env_info("PickCube")["expert_phases"]);
}

TEST(DemoGeneration, RenderStoresFrames) {
  TempDir dir("render");
  ig::sim::GenerationOptions o;
  o.task = "PickCube";
  o.num = 1;
  o.render = ig::sim::RenderOptions{32, 32, "base_camera"};
  o.out_dir = dir.path.string();
  const auto res = ig::sim::generate_demos(o);
  EXPECT_EQ(fs::path(res.h5_path).filename(), "trajectory.rgb.pd_joint_delta_pos.h5");
  ig::DemoReader r(res.h5_path);
  ASSERT_TRUE(r.has_frames());
  const ig::Episode e = r.read(0, true);
  EXPECT_EQ(e.frames.shape, (std::vector<int64_t>{e.length() + 1, 32, 32, 3}));
  EXPECT_EQ(e.camera, "base_camera");
  // Not a blank image: the scene has more than one colour.
  uint8_t lo = 255, hi = 0;
  for (uint8_t v : e.frames.data) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_GT(hi - lo, 50);
}
