// replay_episode (src/sim/recording/replay.h): a stored episode replayed from
// env_states[0] reproduces its observations; frames can be re-rendered.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <unistd.h>

#include <filesystem>

#include "core/error.h"
#include "data/demo_file.h"
#include "sim/experts/expert.h"
#include "sim/recording/replay.h"

namespace fs = std::filesystem;

TEST(Replay, ReproducesObservationsThroughTheFile) {
  // Through a file, so env_states are the float32 values ManiSkill2's
  // layout stores: replay starts from the rounded state.
  const fs::path dir = fs::path(IG_BINARY_DIR) / "test_tmp" / ("replay_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "d.h5").string();
  for (const std::string task : {"PickCube", "StackCube"}) {
    const auto styles = ig::sim::expert_styles(task);
    {
      ig::DemoWriter w(path, ig::sim::env_info(task));
      for (size_t s = 0; s < styles.size(); ++s) {
        ig::sim::ExpertRun run = ig::sim::run_expert(task, styles[s], 100 + s);
        run.episode.episode_id = static_cast<int64_t>(s);
        w.append(run.episode);
      }
      w.commit();
    }
    ig::DemoReader r(path);
    auto env = ig::sim::make_env(task);
    double worst = 0;
    for (int64_t i = 0; i < r.size(); ++i) {
      const ig::Episode ep = r.read(i);
      const ig::sim::ReplayResult res = ig::sim::replay_episode(*env, ep);
      EXPECT_EQ(res.episode.obs.shape, ep.obs.shape);
      EXPECT_TRUE(res.episode.frames.empty());
      worst = std::max(worst, res.max_obs_deviation);
    }
    std::printf("%s: max |obs replayed - stored| over %lld episodes = %.3g\n", task.c_str(),
                static_cast<long long>(r.size()), worst);
    EXPECT_LT(worst, 1e-4) << task;
  }
  fs::remove_all(dir);
}

TEST(Replay, RerendersTheSameFrames) {
  const ig::sim::RenderOptions ro{32, 32, "base_camera"};
  const auto style = ig::sim::expert_styles("PickCube").front();
  ig::sim::ExpertRun run = ig::sim::run_expert("PickCube", style, 5, nlohmann::json::object(), &ro);
  ASSERT_FALSE(run.episode.frames.empty());
  ig::Episode stripped = run.episode;
  stripped.frames = ig::Array<uint8_t>();
  auto env = ig::sim::make_env("PickCube");
  const ig::sim::ReplayResult res = ig::sim::replay_episode(*env, stripped, &ro);
  ASSERT_EQ(res.episode.frames.shape, run.episode.frames.shape);
  double diff = 0;
  for (size_t i = 0; i < res.episode.frames.data.size(); ++i)
    diff += std::abs(int(res.episode.frames.data[i]) - int(run.episode.frames.data[i]));
  diff /= static_cast<double>(res.episode.frames.data.size());
  std::printf("mean |pixel replayed - recorded| = %.4f\n", diff);
  EXPECT_LT(diff, 0.5);
}

TEST(Replay, RejectsEpisodesOfAnotherSimulator) {
  ig::DemoReader r(std::string(IG_SHARED_DIR) + "/fixtures/real-demos/maniskill2_pickcube_v3_sim2real/trajectory.h5");
  auto env = ig::sim::make_env("PickCube");
  try {
    ig::sim::replay_episode(*env, r.read(0));
    FAIL() << "expected an error";
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("actions"), std::string::npos) << e.what();
  }
}
