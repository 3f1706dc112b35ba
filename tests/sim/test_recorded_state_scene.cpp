// Real ManiSkill3 recordings (tests/fixtures/maniskill3/) placed state by
// state into our scenes: the arm and objects land where the file says, the
// TCP from our Panda kinematics sits between the fingers on the cube at the
// recorded grasp, our contacts see that grasp, and what does not fit (peg
// sizes unrecorded, a mobile robot, an unknown environment) is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/json_file.h"
#include "data/demo_file.h"
#include "data/obs_layout.h"
#include "sim/recorded_state_scene.h"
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

TEST(RecordedStateScene, RefusesStatesThatDoNotFit) {
  const ig::DemoReader peg(kMs3 + "PegInsertionSide-v1_20241130_220352.h5");
  std::string msg = error_of([&] { ig::sim::RecordedStateScene(peg.env_id(), peg.layout(0), peg.path()); });
  EXPECT_TRUE(has(msg, peg.path() + ": traj_0/env_states/actors/peg")) << msg;
  EXPECT_TRUE(has(msg, "object sizes missing")) << msg;

  const ig::DemoReader mobile(kMs3 + "ridgebackur10e_PickCube-v1_20241206_124916.h5");
  msg = error_of([&] { ig::sim::RecordedStateScene(mobile.env_id(), mobile.layout(0), mobile.path()); });
  EXPECT_TRUE(has(msg, "traj_0/env_states/articulations/ridgebackur10e: robot 'ridgebackur10e' is not the Panda")) << msg;

  const ig::DemoReader pick(kMs3 + "PickCube-v1_20241202_082132.h5");
  msg = error_of([&] { ig::sim::RecordedStateScene("PushCube-v1", pick.layout(0), pick.path()); });
  EXPECT_TRUE(has(msg, "no scene of ours for 'PushCube-v1' (known: PickCube-v1, StackCube-v1)")) << msg;
  for (const auto& m : {msg}) EXPECT_EQ(m.find('\n'), std::string::npos);
}
