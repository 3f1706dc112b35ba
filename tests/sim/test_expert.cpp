// Scripted experts: every style solves each task for a fixed seed, the
// recording has ManiSkill2's shapes, phases advance in order, and
// replaying the actions from the first env_state reproduces everything.
#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/experts/expert.h"

namespace {

using ig::sim::run_expert;

class ExpertTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(ExpertTest, SolvesAndRecordsTheEpisode) {
  const auto& [task, style] = GetParam();
  auto run = run_expert(task, style, 7, nlohmann::json::object(), nullptr);
  const auto& ep = run.episode;
  ASSERT_TRUE(run.success) << task << "/" << style;
  const int64_t T = ep.length();
  auto env = ig::sim::make_env(task);
  EXPECT_GT(T, 10);
  EXPECT_LE(T, env->max_episode_steps());
  EXPECT_EQ(ep.actions.shape, (std::vector<int64_t>{T, 8}));
  EXPECT_EQ(ep.obs.shape, (std::vector<int64_t>{T + 1, env->obs_dim()}));
  EXPECT_EQ(ep.env_states.dim(0), T + 1);
  EXPECT_EQ(static_cast<int64_t>(ep.success.size()), T);
  EXPECT_EQ(static_cast<int64_t>(ep.phase.size()), T);
  // Episodes end at success, at most a few steps after the first one.
  EXPECT_EQ(ep.success[T - 1], 1);
  int64_t first = std::find(ep.success.begin(), ep.success.end(), 1) - ep.success.begin();
  EXPECT_GE(first, T - 10);
  for (const auto& [name, v] : ep.flags) EXPECT_EQ(static_cast<int64_t>(v.size()), T) << name;
  EXPECT_TRUE(ep.flags.count("success"));
  EXPECT_EQ(ep.style, style);
  EXPECT_EQ(ep.episode_seed, 7);
  EXPECT_EQ(ep.reset_kwargs.at("seed"), 7);
  EXPECT_EQ(ep.info.at("elapsed_steps"), T);
  EXPECT_EQ(ep.info.at("success"), true);
  // Phases start at 0, never decrease, and reach the last one.
  const int n_phases = static_cast<int>(ig::sim::expert_phases(task).size());
  EXPECT_EQ(ep.phase.front(), 0);
  for (int64_t t = 1; t < T; ++t) EXPECT_GE(ep.phase[t], ep.phase[t - 1]);
  EXPECT_EQ(ep.phase.back(), n_phases - 1);
  for (int p = 0; p < n_phases; ++p)
    EXPECT_NE(std::find(ep.phase.begin(), ep.phase.end(), p), ep.phase.end()) << "phase " << p << " skipped";
  for (float a : ep.actions.data) {
    EXPECT_GE(a, -1.0f);
    EXPECT_LE(a, 1.0f);
  }
  // Replay: the first env_state and the actions reproduce obs exactly.
  env->reset(123);
  env->set_state(std::vector<float>(ep.env_states.row(0), ep.env_states.row(1)));
  for (int64_t t = 0; t < T; ++t) {
    auto o = env->step(ep.actions.row(t));
    ASSERT_EQ(o, std::vector<float>(ep.obs.row(t + 1), ep.obs.row(t + 2))) << "step " << t;
  }
  EXPECT_TRUE(env->evaluate().at("success"));
}

INSTANTIATE_TEST_SUITE_P(AllStyles, ExpertTest,
                         ::testing::Combine(::testing::Values("PickCube", "StackCube"),
                                            ::testing::Values("direct", "high_arc", "cautious")));

TEST(Expert, StylesDifferForTheSameScene) {
  auto a = run_expert("PickCube", "direct", 1, nlohmann::json::object(), nullptr).episode;
  auto b = run_expert("PickCube", "cautious", 1, nlohmann::json::object(), nullptr).episode;
  EXPECT_EQ(a.obs.row(0)[38], b.obs.row(0)[38]);  // same cube
  EXPECT_NE(a.length(), b.length());
}

TEST(Expert, SameSeedAndStyleGiveTheSameEpisode) {
  auto a = run_expert("StackCube", "cautious", 5, nlohmann::json::object(), nullptr).episode;
  auto b = run_expert("StackCube", "cautious", 5, nlohmann::json::object(), nullptr).episode;
  EXPECT_EQ(a.actions.data, b.actions.data);
  EXPECT_EQ(a.obs.data, b.obs.data);
}

TEST(Expert, RecordsFramesWhenAsked) {
  ig::sim::RenderOptions ro{32, 24, "base_camera"};
  auto ep = run_expert("PickCube", "direct", 2, nlohmann::json::object(), &ro).episode;
  EXPECT_EQ(ep.frames.shape, (std::vector<int64_t>{ep.length() + 1, 24, 32, 3}));
}

TEST(Expert, EnvInfoAndNames) {
  auto info = ig::sim::env_info("StackCube");
  EXPECT_EQ(info.at("env_id"), "StackCube-v0");
  EXPECT_EQ(info.at("max_episode_steps"), 200);
  EXPECT_EQ(info.at("env_kwargs").at("control_mode"), "pd_joint_delta_pos");
  EXPECT_EQ(info.at("env_kwargs").at("obs_mode"), "state");
  EXPECT_EQ(info.at("obs_dim"), 55);
  EXPECT_EQ(info.at("expert_phases").size(), 8u);
  EXPECT_GE(ig::sim::expert_styles("PickCube").size(), 3u);
  EXPECT_EQ(ig::sim::expert_phases("PickCube").front(), "start");
  EXPECT_THROW(ig::sim::expert_styles("Nope"), ig::Error);
  EXPECT_THROW(run_expert("PickCube", "sloppy", 0, nlohmann::json::object(), nullptr), ig::Error);
}

}  // namespace
