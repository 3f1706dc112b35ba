// The Panda built in MJCF must have the real arm's kinematics: compare
// MuJoCo's flange, hand and TCP poses with an independent modified-DH
// forward kinematics (method.md §7) at random joint configurations.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "sim/world/mujoco_env.h"
#include "sim/robot/panda_mjcf.h"
#include "sim/tasks/pick_cube.h"

namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// Craig's modified DH link transform: RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
Mat4 mdh(double a, double alpha, double d, double theta) {
  double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(theta), st = std::sin(theta);
  return {{{ct, -st, 0, a}, {st * ca, ct * ca, -sa, -sa * d}, {st * sa, ct * sa, ca, ca * d}, {0, 0, 0, 1}}};
}

Mat4 identity() { return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}; }

// Base -> flange (link8) for joint angles q, base at the world pose.
Mat4 dh_flange(const std::array<double, 7>& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double al[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Mat4 T = identity();
  T[0][3] = ig::sim::panda::kBasePos[0];
  for (int i = 0; i < 7; ++i) T = mul(T, mdh(a[i], al[i], d[i], q[i]));
  return mul(T, mdh(0, 0, 0.107, 0));
}

void expect_pose(const Mat4& T, const mjtNum* pos, const mjtNum* xmat, double tol, const char* what) {
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(T[r][3], pos[r], tol) << what << " position " << r;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(T[r][c], xmat[3 * r + c], tol) << what << " rotation " << r << c;
  }
}

TEST(PandaKinematics, MatchesModifiedDhAtRandomConfigurations) {
  ig::sim::PickCube env;
  env.reset(0);
  const mjModel* m = env.model();
  mjData* d = env.data();
  const auto& robot = env.robot();
  const int flange = mj_name2id(m, mjOBJ_BODY, "panda_link8");
  ASSERT_GE(flange, 0);
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, 7> q;
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(ig::sim::panda::kLower[i], ig::sim::panda::kUpper[i])(rng);
    for (int i = 0; i < 7; ++i) d->qpos[robot.qpos_adr[i]] = q[i];
    mj_kinematics(m, d);
    Mat4 F = dh_flange(q);
    expect_pose(F, d->xpos + 3 * flange, d->xmat + 9 * flange, 1e-9, "flange");
    // Hand: -45 deg about the flange z; TCP 0.1034 further along z.
    Mat4 H = mul(F, mdh(0, 0, 0, -M_PI / 4));
    expect_pose(H, d->xpos + 3 * robot.hand_body, d->xmat + 9 * robot.hand_body, 1e-9, "hand");
    Mat4 tcp = mul(H, mdh(0, 0, ig::sim::panda::kTcpOffset, 0));
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(tcp[r][3], d->site_xpos[3 * robot.tcp_site + r], 1e-9);
  }
}

TEST(PandaKinematics, JointLimitsTorquesAndMasses) {
  ig::sim::PickCube env;
  const mjModel* m = env.model();
  const auto& robot = env.robot();
  double arm_mass = 0;
  for (int i = 0; i < 7; ++i) {
    int j = m->dof_jntid[robot.dof_adr[i]];
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], ig::sim::panda::kLower[i]);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], ig::sim::panda::kUpper[i]);
    int a = robot.actuator[i];
    EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * a + 1], i < 4 ? 87.0 : 12.0);
    EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * a], i < 4 ? -87.0 : -12.0);
    arm_mass += m->body_mass[m->jnt_bodyid[j]];
  }
  EXPECT_NEAR(arm_mass, 16.3, 1.0);  // links 1-7 of the real arm
  for (int k = 0; k < 2; ++k) {
    int j = m->dof_jntid[robot.dof_adr[7 + k]];
    EXPECT_EQ(m->jnt_type[j], mjJNT_SLIDE);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], 0.0);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], 0.04);
  }
  // No welds or other equality constraints: grasping is contact only.
  EXPECT_EQ(m->neq, 0);
  EXPECT_EQ(m->nmesh, 0);
}

}  // namespace
