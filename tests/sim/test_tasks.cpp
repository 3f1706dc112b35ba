// PickCube and StackCube: seeded resets, ManiSkill2 observation layout and
// randomisation, exact state save/restore, task flags and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sim/tasks/pick_cube.h"
#include "sim/tasks/stack_cube.h"

namespace {

using ig::sim::make_env;

double norm3(const float* a, const float* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(Tasks, MakeEnvKnowsTasksAndRejectsUnknownOnes) {
  EXPECT_EQ(make_env("PickCube")->obs_dim(), 51);
  EXPECT_EQ(make_env("StackCube")->obs_dim(), 55);
  EXPECT_EQ(make_env("PickCube")->env_id(), "PickCube-v0");
  try {
    make_env("PickCubee");
    FAIL() << "no error";
  } catch (const ig::Error& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("PickCubee"), std::string::npos) << msg;
    EXPECT_NE(msg.find("PickCube, StackCube"), std::string::npos) << msg;
  }
}

TEST(Tasks, SameSeedSameSceneDifferentSeedDifferentScene) {
  for (const char* task : {"PickCube", "StackCube"}) {
    auto a = make_env(task), b = make_env(task);
    a->reset(11);
    b->reset(11);
    EXPECT_EQ(a->observation(), b->observation()) << task;
    EXPECT_EQ(a->get_state(), b->get_state()) << task;
    b->reset(12);
    EXPECT_NE(a->observation(), b->observation()) << task;
    // A reset after stepping gives the same scene again.
    float act[8] = {0.3f, 0.3f, 0, 0, 0, 0, 0, -1};
    b->step(act);
    b->reset(11);
    EXPECT_EQ(a->observation(), b->observation()) << task;
    EXPECT_EQ(b->elapsed_steps(), 0);
  }
}

TEST(Tasks, PickCubeObservationLayoutAndRandomisation) {
  ig::sim::PickCube env;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    env.reset(seed);
    auto o = env.observation();
    ASSERT_EQ(o.size(), 51u);
    // agent: qpos 9 (rest pose + noise, fingers 0.04), qvel 9, base pose.
    EXPECT_NEAR(o[1], M_PI / 8, 0.1);
    EXPECT_NEAR(o[3], -5 * M_PI / 8, 0.1);
    EXPECT_FLOAT_EQ(o[7], 0.04f);
    EXPECT_FLOAT_EQ(o[8], 0.04f);
    for (int i = 9; i < 18; ++i) EXPECT_EQ(o[i], 0.0f);
    EXPECT_FLOAT_EQ(o[18], -0.615f);
    EXPECT_FLOAT_EQ(o[21], 1.0f);  // base quat w
    const float* tcp = &o[25];
    const float* goal = &o[32];
    const float* tcp_to_goal = &o[35];
    const float* obj = &o[38];
    const float* tcp_to_obj = &o[45];
    const float* obj_to_goal = &o[48];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(tcp_to_goal[k], goal[k] - tcp[k], 1e-6);
      EXPECT_NEAR(tcp_to_obj[k], obj[k] - tcp[k], 1e-6);
      EXPECT_NEAR(obj_to_goal[k], goal[k] - obj[k], 1e-6);
    }
    // TCP quaternion: the hand points down (rotated ~180 deg about x).
    EXPECT_GT(std::fabs(o[29]), 0.95f);
    // Cube on the table within +-0.1, upright (yaw only).
    EXPECT_LE(std::fabs(obj[0]), 0.1f);
    EXPECT_LE(std::fabs(obj[1]), 0.1f);
    EXPECT_NEAR(obj[2], 0.02f, 1e-4);
    EXPECT_NEAR(obj[4], 0.0f, 1e-6);
    EXPECT_NEAR(obj[5], 0.0f, 1e-6);
    // Goal: xy within +-0.1, z in [0.02, 0.52], >= 5 cm from the cube.
    EXPECT_LE(std::fabs(goal[0]), 0.1f);
    EXPECT_LE(std::fabs(goal[1]), 0.1f);
    EXPECT_GE(goal[2], 0.02f);
    EXPECT_LE(goal[2], 0.52f);
    EXPECT_GT(norm3(goal, obj), 0.05);
    auto flags = env.evaluate();
    EXPECT_FALSE(flags.at("success"));
    EXPECT_FALSE(flags.at("is_grasped"));
    EXPECT_TRUE(flags.at("is_robot_static"));
    EXPECT_FALSE(flags.at("is_obj_placed"));
  }
}

TEST(Tasks, StackCubeObservationLayoutAndRandomisation) {
  ig::sim::StackCube env;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    env.reset(seed);
    auto o = env.observation();
    ASSERT_EQ(o.size(), 55u);
    const float* tcp = &o[25];
    const float* a = &o[32];
    const float* b = &o[39];
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(o[46 + k], a[k] - tcp[k], 1e-6);
      EXPECT_NEAR(o[49 + k], b[k] - tcp[k], 1e-6);
      EXPECT_NEAR(o[52 + k], b[k] - a[k], 1e-6);
    }
    EXPECT_NEAR(a[2], 0.02f, 1e-4);
    EXPECT_NEAR(b[2], 0.02f, 1e-4);
    // Not overlapping: centres at least two circumscribed radii apart.
    EXPECT_GT(std::hypot(a[0] - b[0], a[1] - b[1]), 2 * (std::sqrt(2.0) * 0.02 + 0.001));
    EXPECT_LE(std::fabs(a[0]), 0.2f);
    EXPECT_LE(std::fabs(a[1]), 0.3f);
    auto flags = env.evaluate();
    EXPECT_FALSE(flags.at("is_cubeA_on_cubeB"));
    EXPECT_FALSE(flags.at("is_cubeA_grasped"));
    EXPECT_TRUE(flags.at("is_cubeA_static"));
    EXPECT_FALSE(flags.at("success"));
  }
}

TEST(Tasks, StackCubeOnFlagFollowsManiSkillThresholds) {
  ig::sim::StackCube env;
  env.reset(2);
  mjData* d = env.data();
  const mjModel* m = env.model();
  auto put_a = [&](double dx, double dy, double dz) {
    int qa = m->jnt_qposadr[m->body_jntadr[env.cube_a()]];
    int qb = m->jnt_qposadr[m->body_jntadr[env.cube_b()]];
    d->qpos[qa] = d->qpos[qb] + dx;
    d->qpos[qa + 1] = d->qpos[qb + 1] + dy;
    d->qpos[qa + 2] = d->qpos[qb + 2] + dz;
    env.forward();
    return env.evaluate().at("is_cubeA_on_cubeB");
  };
  EXPECT_TRUE(put_a(0, 0, 0.04));
  EXPECT_TRUE(put_a(0.033, 0, 0.04));
  EXPECT_FALSE(put_a(0.034, 0, 0.04));
  EXPECT_TRUE(put_a(0, 0, 0.0449));
  EXPECT_FALSE(put_a(0, 0, 0.0451));
  EXPECT_FALSE(put_a(0, 0, 0.0349));
}

TEST(Tasks, SetStateReproducesTheFollowingObservationsExactly) {
  for (const char* task : {"PickCube", "StackCube"}) {
    auto a = make_env(task), b = make_env(task);
    a->reset(4);
    b->reset(99);  // a different scene, overwritten by set_state
    float act[8] = {0.4f, 0.3f, -0.2f, -0.3f, 0.1f, 0.2f, 0.0f, -1.0f};
    for (int t = 0; t < 5; ++t) a->step(act);
    b->set_state(a->get_state());
    EXPECT_EQ(a->observation(), b->observation()) << task;
    for (int t = 0; t < 10; ++t) {
      act[0] = -act[0];
      EXPECT_EQ(a->step(act), b->step(act)) << task << " step " << t;
    }
    EXPECT_EQ(a->evaluate(), b->evaluate()) << task;
  }
}

TEST(Tasks, BadResetOptionsAndStatesAreErrors) {
  ig::sim::PickCube env;
  EXPECT_THROW(env.reset(0, {{"cube_size", 3}}), ig::Error);
  EXPECT_NO_THROW(env.reset(0, {{"seed", 0}}));
  EXPECT_THROW(env.set_state(std::vector<float>(5, 0.0f)), ig::Error);
  auto s = env.get_state();
  s[3] = NAN;
  EXPECT_THROW(env.set_state(s), ig::Error);
}

}  // namespace
