// TurnFaucet on the real robot scene: the 43-D observation, model choice,
// flags from hand-set states, exact state round trip, the expert.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "sim/experts/expert.h"
#include "sim/rendering/png_file.h"
#include "sim/tasks/turn_faucet.h"

using namespace ig::sim;

TEST(TurnFaucetTask, ObservationIsTheFortyThreeDLayout) {
  TurnFaucet env;
  env.reset(4, {{"model_id", "lever_long"}});  // asymmetric: its centre of mass moves as it turns
  const auto& f = env.faucet();
  EXPECT_EQ(f.id, "lever_long");
  const auto o = env.observation();
  ASSERT_EQ(o.size(), 43u);
  const auto tcp = env.robot().tcp_pose(env.data());
  for (int k = 0; k < 7; ++k) EXPECT_FLOAT_EQ(o[25 + k], static_cast<float>(tcp[k]));
  const double range = f.q_max - f.q_min;
  EXPECT_NEAR(o[32], 0.9 * range, 1e-6);  // target_angle_diff: the episode starts at q_min
  const auto axis = env.joint_axis(), com = env.handle_com();
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(o[33 + k], static_cast<float>(axis[k]));
    EXPECT_FLOAT_EQ(o[36 + k], static_cast<float>(com[k]));  // target_link_pos (at reset)
    EXPECT_FLOAT_EQ(o[39 + k], static_cast<float>(com[k]));  // curr_target_link_pos (now)
  }
  EXPECT_NEAR(o[42], 0.9 * range, 1e-6);  // angle_dist
  // Turning the handle moves only the current values.
  env.data()->qpos[env.model()->jnt_qposadr[mj_name2id(env.model(), mjOBJ_JOINT, "faucet_joint")]] += 0.5;
  env.forward();
  const auto o2 = env.observation();
  EXPECT_FLOAT_EQ(o2[32], o[32]);
  EXPECT_FLOAT_EQ(o2[36], o[36]);
  EXPECT_NE(o2[39], o[39]);
  EXPECT_NEAR(o2[42], 0.9 * range - 0.5, 1e-5);
}

TEST(TurnFaucetTask, ModelFromKwargsOrSeedAndBadIds) {
  TurnFaucet env;
  env.reset(13);
  EXPECT_EQ(env.faucet().id, faucet_model_for_seed(13));
  env.reset(13, {{"model_id", "zs_tbar"}});
  EXPECT_EQ(env.faucet().id, "zs_tbar");
  EXPECT_GE(mj_name2id(env.model(), mjOBJ_GEOM, "handle_bar"), 0);  // the scene really changed
  try {
    env.reset(0, {{"model_id", "gold_tap"}});
    FAIL();
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("reset_kwargs: model_id: unknown faucet 'gold_tap' (known: lever_short"),
              std::string::npos);
  }
  EXPECT_THROW(env.reset(0, {{"model_id", 3}}), ig::Error);
  EXPECT_THROW(env.reset(0, {{"peg_radius", 0.02}}), ig::Error);
}

TEST(TurnFaucetTask, SuccessOncePastTheTargetAngle) {
  TurnFaucet env;
  env.reset(2);
  auto flags = env.evaluate();
  EXPECT_FALSE(flags.at("success"));
  EXPECT_FALSE(flags.at("is_contacted"));
  const int q = env.model()->jnt_qposadr[mj_name2id(env.model(), mjOBJ_JOINT, "faucet_joint")];
  env.data()->qpos[q] = env.target_angle() - 0.01;
  env.forward();
  EXPECT_FALSE(env.evaluate().at("success"));
  env.data()->qpos[q] = env.target_angle() + 0.01;
  env.forward();
  EXPECT_TRUE(env.evaluate().at("success"));
}

TEST(TurnFaucetTask, StateRoundTripIncludesTheEpisodeStartValues) {
  TurnFaucet env;
  env.reset(6);
  float act[8] = {0.2f, 0.3f, -0.1f, 0.2f, 0, -0.2f, 0.1f, -1};
  for (int i = 0; i < 4; ++i) env.step(act);
  const auto s = env.get_state();
  const auto o = env.observation();
  std::vector<std::vector<float>> ref;
  for (int i = 0; i < 4; ++i) ref.push_back(env.step(act));
  TurnFaucet other;
  other.reset(6);
  other.set_state(s);
  EXPECT_EQ(other.observation(), o);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(other.step(act), ref[i]) << i;
}

TEST(TurnFaucetTask, ExpertTurnsTheHandleThroughItsPhasesInEveryStyle) {
  for (const auto& style : expert_styles("TurnFaucet")) {
    SCOPED_TRACE(style);
    const auto run = run_expert("TurnFaucet", style, 1);
    ASSERT_TRUE(run.success);
    const auto& ep = run.episode;
    EXPECT_EQ(ep.phase.back(), static_cast<int>(expert_phases("TurnFaucet").size()) - 1);
    for (size_t t = 1; t < ep.phase.size(); ++t) EXPECT_GE(ep.phase[t], ep.phase[t - 1]);
    const auto& c = ep.flags.at("is_contacted");
    const auto& s = ep.flags.at("success");
    EXPECT_LT(std::find(c.begin(), c.end(), 1) - c.begin(), std::find(s.begin(), s.end(), 1) - s.begin());
  }
}

TEST(TurnFaucetTask, WritesAPictureOfEveryFaucetModel) {
  // build/pictures/faucet_<id>.png (docs/pictures/ holds copies), from a
  // camera close to the faucet so its geometry is visible.
  const std::string dir = std::string(IG_BINARY_DIR) + "/pictures";
  std::filesystem::create_directories(dir);
  TurnFaucet env;
  for (const auto& f : faucet_models()) {
    env.reset(0, {{"model_id", f.id}});
    const auto img = env.render({256, 256, "faucet_camera"});
    ASSERT_EQ(img.shape, (std::vector<int64_t>{256, 256, 3}));
    // The handle colour (blue for training, orange for zero-shot) is in view.
    int handle_pixels = 0;
    for (int64_t i = 0; i < 256 * 256; ++i) {
      const uint8_t r = img.data[3 * i], g = img.data[3 * i + 1], b = img.data[3 * i + 2];
      handle_pixels += f.zero_shot ? (r > 150 && g < 140 && b < 90) : (b > 120 && r < 90 && b > g + 30);
    }
    EXPECT_GT(handle_pixels, 30) << f.id;
    write_png(dir + "/faucet_" + f.id + ".png", img);
  }
}
