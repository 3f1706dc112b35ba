// PegInsertionSide on the real robot scene: observation layout, seeded
// resets and size options, flags from hand-set states, the expert.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "sim/experts/expert.h"
#include "sim/rendering/png_file.h"
#include "sim/tasks/peg_insertion.h"

using namespace ig::sim;

namespace {

// Puts the peg (free joint) so that its head sits at hole-frame point h,
// the peg axis along the hole axis, at rest; recomputes everything.
void place_peg_in_hole_frame(PegInsertionSide& env, const std::array<double, 3>& h) {
  const mjModel* m = env.model();
  mjData* d = env.data();
  const auto hole = env.hole_pose();
  const double L = env.size().half_length;
  mjtNum q[4] = {hole[3], hole[4], hole[5], hole[6]}, local[3] = {h[0] - L, h[1], h[2]}, w[3];
  mju_rotVecQuat(w, local, q);
  mjtNum* qpos = d->qpos + m->jnt_qposadr[m->body_jntadr[env.peg_body()]];
  for (int k = 0; k < 3; ++k) qpos[k] = hole[k] + w[k];
  for (int k = 0; k < 4; ++k) qpos[3 + k] = q[k];
  env.forward();
}

}  // namespace

TEST(PegInsertion, ObservationIsManiSkill2sFiftyDLayout) {
  PegInsertionSide env;
  env.reset(3);
  const auto o = env.observation();
  ASSERT_EQ(o.size(), 50u);
  const auto tcp = env.robot().tcp_pose(env.data());
  const auto peg = env.peg_pose();
  const auto hole = env.hole_pose();
  for (int k = 0; k < 7; ++k) {
    EXPECT_FLOAT_EQ(o[25 + k], static_cast<float>(tcp[k]));
    EXPECT_FLOAT_EQ(o[32 + k], static_cast<float>(peg[k]));
    EXPECT_FLOAT_EQ(o[42 + k], static_cast<float>(hole[k]));
  }
  EXPECT_FLOAT_EQ(o[39], static_cast<float>(env.size().half_length));
  EXPECT_FLOAT_EQ(o[40], static_cast<float>(env.size().radius));
  EXPECT_FLOAT_EQ(o[41], static_cast<float>(env.size().radius));
  EXPECT_NEAR(o[49], env.size().radius + 0.003, 1e-7);
  // ManiSkill2's ranges: peg on the near side lying flat, box further away.
  EXPECT_NEAR(peg[2], env.size().radius, 1e-3);
  EXPECT_GT(hole[1], peg[1]);
  EXPECT_GE(env.size().half_length, 0.075);
  EXPECT_LE(env.size().half_length, 0.125);
}

TEST(PegInsertion, SeededResetAndSizeOptions) {
  PegInsertionSide a, b;
  a.reset(11);
  b.reset(11);
  EXPECT_EQ(a.observation(), b.observation());
  b.reset(12);
  EXPECT_NE(a.observation(), b.observation());
  // Sizes from reset_kwargs; the rest of the scene is still the seed's.
  b.reset(11, {{"peg_half_length", 0.14}, {"peg_radius", 0.012}});
  EXPECT_DOUBLE_EQ(b.size().half_length, 0.14);
  EXPECT_DOUBLE_EQ(b.size().radius, 0.012);
  EXPECT_NEAR(b.observation()[49], 0.015, 1e-7);
  EXPECT_NEAR(b.peg_pose()[0], a.peg_pose()[0], 1e-6);
  // The collision box really has the new size.
  const int g = mj_name2id(b.model(), mjOBJ_GEOM, "peg");
  EXPECT_NEAR(b.model()->geom_size[3 * g], 0.14, 1e-12);
}

TEST(PegInsertion, BadOptionsAreOneLineErrors) {
  PegInsertionSide env;
  auto message = [&](const nlohmann::json& kw) {
    try {
      env.reset(0, kw);
    } catch (const ig::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{"peg_radius", 0.1}, {"peg_half_length", 0.08}}).find("reset_kwargs: peg_radius"),
            std::string::npos);
  EXPECT_NE(message({{"peg_half_length", 0.9}}).find("reset_kwargs: peg_half_length: 0.9 is outside"),
            std::string::npos);
  EXPECT_NE(message({{"peg_radius", "thick"}}).find("must be a number"), std::string::npos);
  EXPECT_NE(message({{"model_id", "lever_short"}}).find("unknown option"), std::string::npos);
}

TEST(PegInsertion, SuccessNeedsTheHeadHalfWayIntoTheHole) {
  PegInsertionSide env;
  env.reset(5);
  EXPECT_FALSE(env.evaluate().at("success"));
  const double L = env.size().half_length;
  place_peg_in_hole_frame(env, {-L + 0.01, 0, 0});  // only 1 cm in
  EXPECT_FALSE(env.evaluate().at("success"));
  place_peg_in_hole_frame(env, {-0.014, 0, 0});
  EXPECT_TRUE(env.evaluate().at("success"));
  EXPECT_FALSE(env.evaluate().at("pre_inserted"));  // not grasped
  place_peg_in_hole_frame(env, {-0.014, env.size().hole_radius() + 0.001, 0});
  EXPECT_FALSE(env.evaluate().at("success"));  // beside the hole
}

TEST(PegInsertion, StateRoundTripReproducesTheEpisode) {
  PegInsertionSide env;
  env.reset(8);
  float act[8] = {0.3f, -0.2f, 0.1f, 0.2f, 0, 0.1f, 0, 1};
  for (int i = 0; i < 5; ++i) env.step(act);
  const auto s = env.get_state();
  std::vector<std::vector<float>> ref;
  for (int i = 0; i < 5; ++i) ref.push_back(env.step(act));
  PegInsertionSide other;
  other.reset(8);  // same scene (the box lives in the model)
  other.set_state(s);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(other.step(act), ref[i]) << i;
}

TEST(PegInsertion, ExpertInsertsThePegThroughItsPhasesInEveryStyle) {
  for (const auto& style : expert_styles("PegInsertionSide")) {
    SCOPED_TRACE(style);
    const auto run = run_expert("PegInsertionSide", style, 1);
    ASSERT_TRUE(run.success);
    const auto& ep = run.episode;
    const auto phases = expert_phases("PegInsertionSide");
    EXPECT_EQ(ep.phase.back(), static_cast<int>(phases.size()) - 1);  // reached "inserted"
    for (size_t t = 1; t < ep.phase.size(); ++t) EXPECT_GE(ep.phase[t], ep.phase[t - 1]);
    // Grasped before pre-inserted before success; the grasp holds to the end.
    auto first = [&](const std::string& f) {
      const auto& v = ep.flags.at(f);
      return std::find(v.begin(), v.end(), 1) - v.begin();
    };
    EXPECT_LT(first("is_grasped"), first("pre_inserted"));
    EXPECT_LT(first("pre_inserted"), first("success"));
    EXPECT_TRUE(ep.flags.at("is_grasped").back());
  }
}

TEST(PegInsertion, WritesScenePictures) {
  const std::string dir = std::string(IG_BINARY_DIR) + "/pictures";
  std::filesystem::create_directories(dir);
  PegInsertionSide env;
  env.reset(0);
  for (const char* cam : {"base_camera", "side_camera"}) {
    const auto img = env.render({256, 256, cam});
    int red_head = 0;  // the peg's head half is red
    for (int64_t i = 0; i < 256 * 256; ++i)
      red_head += img.data[3 * i] > 150 && img.data[3 * i + 1] < 80 && img.data[3 * i + 2] < 80;
    EXPECT_GT(red_head, 20) << cam;
    write_png(dir + std::string("/peg_") + cam + ".png", img);
  }
}
