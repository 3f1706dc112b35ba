// Offscreen rendering through OSMesa: real images of the scene, from both
// cameras, at any resolution; they change when the cube moves. Also writes
// the scene pictures (build/pictures/*.png; docs/pictures/ holds copies).
#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "core/error.h"
#include "sim/world/env.h"
#include "sim/tasks/pick_cube.h"
#include "sim/rendering/png_file.h"

namespace {

int distinct_colours(const ig::Array<uint8_t>& img) {
  std::set<int> c;
  for (size_t i = 0; i + 2 < img.data.size(); i += 3) c.insert(img.data[i] << 16 | img.data[i + 1] << 8 | img.data[i + 2]);
  return static_cast<int>(c.size());
}

long diff_pixels(const ig::Array<uint8_t>& a, const ig::Array<uint8_t>& b) {
  long n = 0;
  for (size_t i = 0; i < a.data.size(); i += 3)
    if (a.data[i] != b.data[i] || a.data[i + 1] != b.data[i + 1] || a.data[i + 2] != b.data[i + 2]) ++n;
  return n;
}

TEST(Render, DefaultFrameIsANonTrivialImage) {
  ig::sim::PickCube env;
  env.reset(0);
  auto img = env.render();
  ASSERT_EQ(img.shape, (std::vector<int64_t>{128, 128, 3}));
  EXPECT_GT(distinct_colours(img), 200);
  // The red cube is visible: some strongly red pixels.
  int red = 0;
  for (size_t i = 0; i < img.data.size(); i += 3)
    if (img.data[i] > 150 && img.data[i + 1] < 60 && img.data[i + 2] < 60) ++red;
  EXPECT_GT(red, 3);
  // Rendering is deterministic.
  EXPECT_EQ(diff_pixels(img, env.render()), 0);
}

TEST(Render, PixelsChangeWhenTheCubeMoves) {
  ig::sim::PickCube env;
  env.reset(0);
  auto before = env.render();
  mjData* d = env.data();
  const mjModel* m = env.model();
  int qa = m->jnt_qposadr[m->body_jntadr[env.cube_body()]];
  d->qpos[qa] += 0.05;
  env.forward();
  auto after = env.render();
  EXPECT_GT(diff_pixels(before, after), 10);
}

TEST(Render, SideCameraAndOtherResolutions) {
  ig::sim::PickCube env;
  env.reset(1);
  auto wide = env.render({320, 200, "side_camera"});
  ASSERT_EQ(wide.shape, (std::vector<int64_t>{200, 320, 3}));
  EXPECT_GT(distinct_colours(wide), 200);
  auto small = env.render({64, 64, "base_camera"});
  ASSERT_EQ(small.shape, (std::vector<int64_t>{64, 64, 3}));
  EXPECT_THROW(env.render({64, 64, "top_camera"}), ig::Error);
  EXPECT_THROW(env.render({0, 64, "base_camera"}), ig::Error);
}

// One context per Env: Envs on different threads render the same scene
// to the same pixels as one thread alone.
TEST(Render, EnvsOnSeveralThreadsRenderIndependently) {
  ig::sim::PickCube ref;
  ref.reset(4);
  const auto want = ref.render();
  std::vector<ig::Array<uint8_t>> got(3);
  std::vector<std::thread> pool;
  for (int k = 0; k < 3; ++k)
    pool.emplace_back([&got, k] {
      ig::sim::PickCube env;
      env.reset(4);
      for (int i = 0; i < 3; ++i) got[k] = env.render();
    });
  for (auto& t : pool) t.join();
  for (const auto& g : got) EXPECT_EQ(diff_pixels(want, g), 0);
}

TEST(Render, WritesScenePictures) {
  const std::string dir = std::string(IG_BINARY_DIR) + "/pictures";
  std::filesystem::create_directories(dir);
  for (const char* task : {"PickCube", "StackCube"}) {
    auto env = ig::sim::make_env(task);
    env->reset(0);
    for (const char* cam : {"base_camera", "side_camera"}) {
      const std::string path = dir + "/" + task + "_" + cam + ".png";
      ig::sim::write_png(path, env->render({256, 256, cam}));
      EXPECT_GT(std::filesystem::file_size(path), 1000u) << path;
    }
  }
}

}  // namespace
