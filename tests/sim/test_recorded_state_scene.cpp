// Real ManiSkill3 recordings (tests/fixtures/maniskill3/) placed state by
// state into our scenes: the arm and objects land where the file says, the
// TCP from our Panda kinematics sits between the fingers on the cube at the
// recorded grasp, our contacts see that grasp, the peg and hole that
// PegInsertionSide-v1 does not record are redrawn from the episode seed, and
// what does not fit (a mobile robot, an unknown environment) is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/files/json_file.h"
#include "data/demo_file.h"
#include "data/obs_layout.h"
#include "sim/recording/maniskill3_peg_draw.h"
#include "sim/recording/numpy_random_state.h"
#include "sim/recording/recorded_state_scene.h"
#include "../support/error_of.h"

namespace {

using ig::test::error_of;
using ig::test::has;

const std::string kMs3 = std::string(IG_SOURCE_DIR) + "/tests/fixtures/maniskill3/";

}  // namespace

TEST(RecordedStateScene, PickCubeStatesLandWhereTheFileSays) {
  const ig::DemoReader r(kMs3 + "PickCube-v1_20241202_082132.h5");
  ig::sim::RecordedStateScene sc(r.env_id(), r.layout(0), r.path());
  EXPECT_EQ(sc.robot(), "panda");
  const ig::ObsLayout& L = ig::obs_layout("PickCube-v1", 42, "test");
  const int64_t tcp = L.field("tcp_pose", "t").offset, goal = L.field("goal_pos", "t").offset,
                obj = L.field("obj_pose", "t").offset, rel = L.field("tcp_to_obj_pos", "t").offset;
  for (int64_t i = 0; i < r.size(); ++i) {
    sc.use(r.layout(i));
    const ig::Episode ep = r.read(i);
    const int64_t g = ig::sim::recorded_grasp_row(sc, ep);
    ASSERT_GT(g, 0) << "episode " << i;
    // Before the approach: open hand far from the cube, no grasp.
    sc.set(ep, 0);
    EXPECT_FALSE(sc.flags().at("is_grasped")) << i;
    EXPECT_GT(sc.tcp_to_object(), 0.05) << i;
    // At the recorded grasp the TCP (our kinematics from the recorded joints)
    // is on the recorded cube, and both fingers press on it in our scene.
    sc.set(ep, g);
    EXPECT_LT(sc.tcp_to_object(), 0.015) << "episode " << i;
    EXPECT_TRUE(sc.flags().at("is_grasped")) << "episode " << i;
    const std::vector<float> o = sc.observation();
    ASSERT_EQ(static_cast<int64_t>(o.size()), 42);
    const ig::Episode& e = ep;
    const int64_t E = e.env_states.dim(1);
    for (int k = 0; k < 9; ++k) EXPECT_EQ(o[k], e.env_states.at(g, E - 18 + k));  // qpos, recorded
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(o[obj + k], e.env_states.at(g, k));        // actors/cube is the first part
      EXPECT_EQ(o[goal + k], e.env_states.at(g, 13 + k));  // then actors/goal_site
      EXPECT_NEAR(o[rel + k], o[obj + k] - o[tcp + k], 1e-6);
    }
    EXPECT_EQ(o[L.field("is_grasped", "t").offset], 1.f);
    std::printf("episode %lld: grasp settles at row %lld, TCP-to-cube %.1f mm\n", static_cast<long long>(i),
                static_cast<long long>(g), 1000 * sc.tcp_to_object());
  }
}

TEST(RecordedStateScene, StackCubeEndsWithCubeAOnCubeB) {
  const ig::DemoReader r(kMs3 + "StackCube-v1_20241130_220123.h5");
  ig::sim::RecordedStateScene sc(r.env_id(), r.layout(0), r.path());
  EXPECT_EQ(sc.robot(), "panda_wristcam");
  for (int64_t i = 0; i < r.size(); ++i) {
    sc.use(r.layout(i));
    const ig::Episode ep = r.read(i);
    sc.set(ep, 0);
    EXPECT_FALSE(sc.flags().at("is_cubeA_on_cubeB"));
    EXPECT_FALSE(sc.flags().at("is_cubeA_grasped"));
    sc.set(ep, ep.length());  // recorded success: A on B, released
    EXPECT_TRUE(sc.flags().at("is_cubeA_on_cubeB")) << "episode " << i;
    EXPECT_FALSE(sc.flags().at("is_cubeA_grasped")) << "episode " << i;
    EXPECT_EQ(static_cast<int64_t>(sc.observation().size()), 48);
    const int64_t g = ig::sim::recorded_grasp_row(sc, ep);
    ASSERT_GT(g, 0);
    sc.set(ep, g);
    EXPECT_TRUE(sc.flags().at("is_cubeA_grasped")) << "episode " << i;
    EXPECT_LT(sc.tcp_to_object(), 0.015) << "episode " << i;
  }
}

// numpy's RandomState, checked against numpy 1.24 itself:
// RandomState(0).random_sample() x3, RandomState(123456789).uniform(0.085,
// 0.125), RandomState(2**32 - 1).random_sample().
TEST(NumpyRandomState, DrawsWhatNumpyDraws) {
  ig::sim::NumpyRandomState r0(0);
  EXPECT_EQ(r0.random_sample(), 0x1.18fe1565f12a8p-1);
  EXPECT_EQ(r0.random_sample(), 0x1.6e2d4cf608733p-1);
  EXPECT_EQ(r0.random_sample(), 0x1.349d66b6e894bp-1);
  ig::sim::NumpyRandomState r1(123456789);
  EXPECT_EQ(r1.uniform(0.085, 0.125), 0x1.b37598cc9bc65p-4);
  ig::sim::NumpyRandomState r2(4294967295u);
  EXPECT_EQ(r2.random_sample(), 0x1.8fe69a3924820p-4);
}

// PegInsertionSide-v1 records no sizes; redrawn from each episode's seed they
// put the peg on the table and the box on it at the recorded reset (z = r,
// z = L), and the redrawn hole offset makes our success test agree with the
// file's success flag at every recorded row.
TEST(RecordedStateScene, PegSizesRedrawnFromTheEpisodeSeedFitTheRecording) {
  const ig::DemoReader r(kMs3 + "PegInsertionSide-v1_20241130_220352.h5");
  ig::sim::RecordedStateScene sc(r.env_id(), r.layout(0), r.path());
  const ig::ObsLayout& L = ig::obs_layout("PegInsertionSide-v1", 43, "test");
  const int64_t half = L.field("peg_half_size", "t").offset, peg = L.field("peg_pose", "t").offset,
                hole_r = L.field("box_hole_radius", "t").offset;
  int64_t rows = 0, agree = 0, successes = 0, grasps = 0, grasped = 0;
  for (int64_t i = 0; i < r.size(); ++i) {
    sc.use(r.layout(i));
    const ig::Episode ep = r.read(i);
    const ig::sim::ManiSkill3PegDraw d = ig::sim::maniskill3_peg_draw(static_cast<uint32_t>(ep.episode_seed));
    sc.set(ep, 0);
    std::vector<float> o = sc.observation();
    ASSERT_EQ(static_cast<int64_t>(o.size()), 43);
    EXPECT_NEAR(o[peg + 2], d.size.radius, 1e-4) << "episode " << i;  // lying on the table
    EXPECT_FLOAT_EQ(o[half], static_cast<float>(d.size.half_length));
    EXPECT_FLOAT_EQ(o[half + 1], static_cast<float>(d.size.radius));
    EXPECT_FLOAT_EQ(o[hole_r], static_cast<float>(d.size.radius + 0.003));
    EXPECT_FALSE(sc.flags().at("is_grasped"));
    int64_t first_pre = -1, first_success = -1;
    for (int64_t t = 1; t <= ep.length(); ++t) {
      sc.set(ep, t);
      const bool file = ep.success[t - 1] != 0;
      ++rows;
      agree += sc.success_in_scene() == file;
      successes += file;
      if (first_pre < 0 && sc.flags().at("pre_inserted")) first_pre = t;
      if (first_success < 0 && file) first_success = t;
    }
    if (first_success > 0) {  // aligned with the hole, holding the peg, before it goes in
      EXPECT_GT(first_pre, 0) << "episode " << i;
      EXPECT_LT(first_pre, first_success) << "episode " << i;
    }
    const int64_t g = ig::sim::recorded_grasp_row(sc, ep);
    if (g > 0) {
      ++grasps;
      sc.set(ep, g);
      grasped += sc.flags().at("is_grasped");
      EXPECT_LT(sc.tcp_to_object(), 0.02) << "episode " << i;
    }
  }
  std::printf("success agreement %lld / %lld rows (%lld successful rows); our contacts see %lld of %lld recorded grasps\n",
              static_cast<long long>(agree), static_cast<long long>(rows), static_cast<long long>(successes),
              static_cast<long long>(grasped), static_cast<long long>(grasps));
  EXPECT_GT(successes, 0);
  EXPECT_EQ(agree, rows);
  EXPECT_GE(grasps, 8);
  EXPECT_EQ(grasped, grasps);
}

TEST(RecordedStateScene, RefusesStatesThatDoNotFit) {
  // A peg whose recorded reset does not fit the sizes its seed draws.
  const ig::DemoReader peg(kMs3 + "PegInsertionSide-v1_20241130_220352.h5");
  ig::sim::RecordedStateScene ps(peg.env_id(), peg.layout(0), peg.path());
  ig::Episode ep = peg.read(0);
  ep.episode_seed = 1;
  std::string msg = error_of([&] { ps.set(ep, 0); });
  EXPECT_TRUE(has(msg, peg.path() + ": traj_0/env_states/actors/peg: the sizes ManiSkill3 draws from episode_seed 1"))
      << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  ep.episode_seed = -3;
  msg = error_of([&] { ps.set(ep, 0); });
  EXPECT_TRUE(has(msg, "traj_0: episode_seed: -3 is not a numpy RandomState seed")) << msg;

  const ig::DemoReader mobile(kMs3 + "ridgebackur10e_PickCube-v1_20241206_124916.h5");
  msg = error_of([&] { ig::sim::RecordedStateScene(mobile.env_id(), mobile.layout(0), mobile.path()); });
  EXPECT_TRUE(has(msg, "traj_0/env_states/articulations/ridgebackur10e: robot 'ridgebackur10e' is not the Panda")) << msg;

  const ig::DemoReader pick(kMs3 + "PickCube-v1_20241202_082132.h5");
  msg = error_of([&] { ig::sim::RecordedStateScene("PushCube-v1", pick.layout(0), pick.path()); });
  EXPECT_TRUE(has(msg, "no scene of ours for 'PushCube-v1' (known: PickCube-v1, StackCube-v1, PegInsertionSide-v1)")) << msg;
  for (const auto& m : {msg}) EXPECT_EQ(m.find('\n'), std::string::npos);
}
