// pd_joint_delta_pos: the action mapping, and that a commanded joint delta
// is actually reached within one control step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "sim/robot/pd_joint_delta_pos.h"
#include "sim/tasks/pick_cube.h"

namespace {

using ig::sim::PdJointDeltaPos;

TEST(Controller, GripperMapsLinearlyToFingerTargets) {
  EXPECT_DOUBLE_EQ(PdJointDeltaPos::gripper_target(-1), -0.01);
  EXPECT_DOUBLE_EQ(PdJointDeltaPos::gripper_target(1), 0.04);
  EXPECT_DOUBLE_EQ(PdJointDeltaPos::gripper_target(0), 0.015);
  EXPECT_DOUBLE_EQ(PdJointDeltaPos::gripper_target(7), 0.04);  // clipped
}

TEST(Controller, ArmTargetIsCurrentQposPlusScaledClippedDelta) {
  ig::sim::PickCube env;
  env.reset(3);
  const auto& r = env.robot();
  mjData* d = env.data();
  float a[8] = {0.5f, -1.0f, 3.0f, 0.0f, 0.25f, -0.25f, 1.0f, -1.0f};
  PdJointDeltaPos::set_targets(r, d, a);
  const double want[7] = {0.05, -0.1, 0.1, 0.0, 0.025, -0.025, 0.1};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(d->ctrl[r.actuator[i]] - d->qpos[r.qpos_adr[i]], want[i], 1e-7);
  EXPECT_DOUBLE_EQ(d->ctrl[r.actuator[7]], -0.01);
  EXPECT_DOUBLE_EQ(d->ctrl[r.actuator[8]], -0.01);
}

// Tracking from the start pose: random deltas of up to 0.02 rad per joint
// must be reached to within a few percent by the end of the step (large
// deltas of the heavy joints are torque-limited; see docs/sim.md).
TEST(Controller, ModerateDeltasAreReachedWithinOneStep) {
  ig::sim::PickCube env;
  env.reset(5);
  const auto start = env.get_state();
  const auto& r = env.robot();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  double sum = 0, worst = 0;
  int n = 0;
  for (int trial = 0; trial < 30; ++trial) {
    env.set_state(start);
    float a[8];
    for (int i = 0; i < 7; ++i) a[i] = u(rng);
    a[7] = 1;
    double target[7];
    for (int i = 0; i < 7; ++i) target[i] = env.data()->qpos[r.qpos_adr[i]] + 0.1 * a[i];
    env.step(a);
    for (int i = 0; i < 7; ++i) {
      double e = std::fabs(env.data()->qpos[r.qpos_adr[i]] - target[i]);
      sum += e;
      worst = std::max(worst, e);
      ++n;
    }
  }
  EXPECT_LT(sum / n, 0.001);  // rad; the deltas average 0.01 rad
  EXPECT_LT(worst, 0.005);
}

TEST(Controller, ZeroActionHoldsThePoseAgainstGravity) {
  ig::sim::PickCube env;
  env.reset(1);
  const auto& r = env.robot();
  double q0[7];
  for (int i = 0; i < 7; ++i) q0[i] = env.data()->qpos[r.qpos_adr[i]];
  float a[8] = {0, 0, 0, 0, 0, 0, 0, 1};
  for (int t = 0; t < 40; ++t) env.step(a);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(env.data()->qpos[r.qpos_adr[i]], q0[i], 1e-3) << "joint " << i;
}

TEST(Controller, NonFiniteActionIsAnError) {
  ig::sim::PickCube env;
  env.reset(1);
  float a[8] = {0, 0, NAN, 0, 0, 0, 0, 1};
  EXPECT_THROW(env.step(a), ig::Error);
}

}  // namespace
