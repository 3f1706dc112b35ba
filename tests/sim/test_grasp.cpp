// Grasping is physical: the cube is held by contact and friction only, a
// lift carries it, opening the gripper drops it, and is_grasped needs both
// fingers pushing along their closing directions.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/experts/expert.h"
#include "sim/robot/grasp_check.h"
#include "sim/tasks/pick_cube.h"

namespace {

// The state of a real expert episode at its first grasped observation.
struct GraspedStart {
  ig::sim::PickCube env;
  std::vector<float> grasped_state, open_state;
  GraspedStart() {
    auto run = ig::sim::run_expert("PickCube", "direct", 3, nlohmann::json::object(), nullptr);
    const auto& ep = run.episode;
    const auto& g = ep.flags.at("is_grasped");
    int t = 0;
    while (t < static_cast<int>(g.size()) && !g[t]) ++t;
    EXPECT_LT(t, static_cast<int>(g.size())) << "expert never grasped";
    const int E = static_cast<int>(ep.env_states.dim(1));
    grasped_state.assign(ep.env_states.row(t + 1), ep.env_states.row(t + 1) + E);
    // The last observation before the fingers start closing ("aligned").
    int aligned = 0;
    while (ep.phase[aligned] < 2) ++aligned;
    open_state.assign(ep.env_states.row(aligned), ep.env_states.row(aligned) + E);
    env.reset(3);
  }
  double cube_z() { return env.data()->xpos[3 * env.cube_body() + 2]; }
};

// Moves the arm straight up for `steps` control steps with joint 2/4
// deltas (the shoulder lifts), gripper value `grip`.
void lift(ig::sim::PickCube& env, float grip, int steps) {
  float a[8] = {0, -0.3f, 0, 0.3f, 0, 0, 0, grip};
  for (int t = 0; t < steps; ++t) env.step(a);
}

TEST(Grasp, ClosedGripperCarriesTheCubeUpAndOpeningDropsIt) {
  GraspedStart s;
  s.env.set_state(s.grasped_state);
  ASSERT_TRUE(s.env.evaluate().at("is_grasped"));
  const double z0 = s.cube_z();
  const double tcp0 = s.env.robot().tcp_pose(s.env.data())[2];
  lift(s.env, -1.0f, 15);
  const double dz_tcp = s.env.robot().tcp_pose(s.env.data())[2] - tcp0;
  EXPECT_GT(dz_tcp, 0.05);
  EXPECT_NEAR(s.cube_z() - z0, dz_tcp, 0.005) << "the cube must rise with the hand";
  EXPECT_TRUE(s.env.evaluate().at("is_grasped"));
  // Open the gripper: nothing holds the cube any more, it falls back.
  float open[8] = {0, 0, 0, 0, 0, 0, 0, 1};
  for (int t = 0; t < 30; ++t) s.env.step(open);
  EXPECT_NEAR(s.cube_z(), 0.02, 0.003) << "the cube must fall to the table";
  EXPECT_FALSE(s.env.evaluate().at("is_grasped"));
}

TEST(Grasp, OpenGripperLiftsNothing) {
  GraspedStart s;
  s.env.set_state(s.open_state);
  lift(s.env, 1.0f, 15);
  EXPECT_NEAR(s.cube_z(), 0.02, 0.002);
}

TEST(Grasp, OneFingerTouchingIsNotAGrasp) {
  GraspedStart s;
  s.env.set_state(s.open_state);  // fingers open (0.04) around the cube
  const mjModel* m = s.env.model();
  mjData* d = s.env.data();
  const auto& r = s.env.robot();
  // Slide the cube (axis-aligned with the fingers) against the left pad.
  int lf = r.finger_body[0];
  const mjtNum* R = d->xmat + 9 * lf;
  double dir[3] = {R[1], R[4], R[7]};  // the left finger's y axis: its opening direction
  auto tcp = r.tcp_pose(d);
  int qa = m->jnt_qposadr[m->body_jntadr[s.env.cube_body()]];
  const double q_left = d->qpos[r.qpos_adr[7]];
  const double off = q_left - 0.02 + 0.0005;  // 0.5 mm into the pad
  for (int k = 0; k < 2; ++k) d->qpos[qa + k] = tcp[k] + dir[k] * off;
  s.env.forward();
  auto f = ig::sim::finger_contact_forces(m, d, r, s.env.cube_body());
  double fl = std::sqrt(f[0][0] * f[0][0] + f[0][1] * f[0][1] + f[0][2] * f[0][2]);
  double fr = std::sqrt(f[1][0] * f[1][0] + f[1][1] * f[1][1] + f[1][2] * f[1][2]);
  EXPECT_GT(fl, ig::sim::kGraspMinForce) << "the left pad touches";
  EXPECT_EQ(fr, 0.0) << "the right pad does not";
  // The force on the left finger pushes it open.
  EXPECT_GT(f[0][0] * dir[0] + f[0][1] * dir[1] + f[0][2] * dir[2], 0.0);
  EXPECT_FALSE(s.env.evaluate().at("is_grasped"));
}

TEST(Grasp, ForceAngleTestUsesTheTaskLimit) {
  GraspedStart s;
  s.env.set_state(s.grasped_state);
  const mjModel* m = s.env.model();
  const mjData* d = s.env.data();
  EXPECT_TRUE(ig::sim::is_grasped(m, d, s.env.robot(), s.env.cube_body(), 30));
  // A limit of 0 deg can never hold for real contacts (friction tilts them).
  EXPECT_FALSE(ig::sim::is_grasped(m, d, s.env.robot(), s.env.cube_body(), 0.0));
}

}  // namespace
