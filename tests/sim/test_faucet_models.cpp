// Faucet models in plain MuJoCo scenes: every model compiles, starts at its
// lower limit, turns the right way when pushed along the tangent at its grip
// point, stops at its upper limit, and never hits the table.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "core/error.h"
#include "sim/tasks/faucet_models.h"
#include "sim/world/mujoco_model.h"

using namespace ig::sim;

namespace {

std::string scene(const FaucetModel& f, double yaw = 0.2) {
  return std::string("<mujoco><compiler angle=\"radian\"/><option timestep=\"0.002\"/><worldbody>"
                     "<geom name=\"floor\" type=\"plane\" size=\"1 1 0.1\"/>") +
         faucet_mjcf(f, {0.02, -0.03, 0}, yaw) + "</worldbody></mujoco>";
}

struct Sim {
  ModelPtr model;
  DataPtr data;
  mjModel* m;
  mjData* d;
  int joint, qadr, handle, grip;
  explicit Sim(const FaucetModel& f)
      : model(load_model_from_xml(scene(f), "faucet " + f.id)), data(mj_makeData(model.get())), m(model.get()),
        d(data.get()) {
    joint = mj_name2id(m, mjOBJ_JOINT, "faucet_joint");
    qadr = m->jnt_qposadr[joint];
    handle = mj_name2id(m, mjOBJ_BODY, "faucet_handle");
    grip = mj_name2id(m, mjOBJ_SITE, "handle_grip");
    mj_forward(m, d);
  }
  double q() const { return d->qpos[qadr]; }
  // World axis and the tangent of the grip point's circle for increasing q.
  void tangent(double t[3]) const {
    const double* a = d->xaxis + 3 * joint;
    double r[3];
    mju_sub3(r, d->site_xpos + 3 * grip, d->xanchor + 3 * joint);
    mju_cross(t, a, r);
    mju_normalize3(t);
  }
};

}  // namespace

TEST(FaucetModels, FixedListWithStableUniqueIds) {
  const auto train = faucet_model_ids(false), zs = faucet_model_ids(true);
  EXPECT_GE(train.size(), 10u);
  EXPECT_GE(zs.size(), 4u);
  std::set<std::string> ids;
  for (const auto& m : faucet_models()) EXPECT_TRUE(ids.insert(m.id).second) << m.id;
  // Stable: these ids are written into demo files and splits.
  EXPECT_EQ(train.front(), "lever_short");
  EXPECT_EQ(zs.front(), "zs_star5");
  EXPECT_EQ(faucet_model_for_seed(0), train[0]);
  EXPECT_EQ(faucet_model_for_seed(13), train[3]);
}

TEST(FaucetModels, ZeroShotGeometryDiffersFromEveryTrainingModel) {
  // Either a family no training model has, or a size at least 1.5x the
  // largest training model of the same family.
  std::map<std::string, double> max_train_arm;
  for (const auto& m : faucet_models())
    if (!m.zero_shot) max_train_arm[m.family] = std::max(max_train_arm[m.family], m.arm_length);
  for (const auto& m : faucet_models()) {
    if (!m.zero_shot) continue;
    const auto it = max_train_arm.find(m.family);
    EXPECT_TRUE(it == max_train_arm.end() || m.arm_length >= 1.5 * it->second) << m.id;
  }
}

TEST(FaucetModels, UnknownIdIsAOneLineErrorListingTheKnownOnes) {
  try {
    faucet_model("golden_tap", "reset_kwargs");
    FAIL();
  } catch (const ig::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("reset_kwargs: model_id: unknown faucet 'golden_tap'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lever_short"), std::string::npos);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
  }
}

TEST(FaucetModels, EveryModelStartsAtItsLowerLimitWithTheGripOnItsArm) {
  for (const auto& f : faucet_models()) {
    SCOPED_TRACE(f.id);
    Sim s(f);
    ASSERT_NE(s.m, nullptr);
    EXPECT_NEAR(s.q(), f.q_min, 1e-12);
    EXPECT_NEAR(s.m->jnt_range[2 * s.joint], f.q_min, 1e-12);
    EXPECT_NEAR(s.m->jnt_range[2 * s.joint + 1], f.q_max, 1e-12);
    // The grip point's distance from the axis (independent geometry).
    double r[3], a[3];
    mju_sub3(r, s.d->site_xpos + 3 * s.grip, s.d->xanchor + 3 * s.joint);
    mju_copy3(a, s.d->xaxis + 3 * s.joint);
    const double along = mju_dot3(r, a);
    const double radial = std::sqrt(mju_dot3(r, r) - along * along);
    EXPECT_NEAR(radial, f.family == "wheel" ? f.arm_length : f.grip_fraction * f.arm_length, 1e-9);
    // The world axis is the model's axis turned by the faucet's yaw (0.2).
    const double c = std::cos(0.2), sn = std::sin(0.2);
    const double ax = c * f.axis[0] - sn * f.axis[1], ay = sn * f.axis[0] + c * f.axis[1];
    EXPECT_NEAR(a[0], ax, 1e-9);
    EXPECT_NEAR(a[1], ay, 1e-9);
    EXPECT_NEAR(a[2], f.axis[2], 1e-9);
  }
}

TEST(FaucetModels, HandleStaysAboveTheTableOverItsWholeRange) {
  for (const auto& f : faucet_models()) {
    SCOPED_TRACE(f.id);
    Sim s(f);
    ASSERT_NE(s.m, nullptr);
    const int floor = mj_name2id(s.m, mjOBJ_GEOM, "floor");
    for (int k = 0; k <= 20; ++k) {
      s.d->qpos[s.qadr] = f.q_min + (f.q_max - f.q_min) * k / 20.0;
      mj_forward(s.m, s.d);
      for (int c = 0; c < s.d->ncon; ++c) {
        const auto& con = s.d->contact[c];
        const bool handle1 = s.m->geom_bodyid[con.geom1] == s.handle, handle2 = s.m->geom_bodyid[con.geom2] == s.handle;
        EXPECT_FALSE((handle1 && con.geom2 == floor) || (handle2 && con.geom1 == floor)) << "at step " << k;
      }
    }
  }
}

TEST(FaucetModels, PushingAlongTheTangentTurnsTheHandleUpToItsLimit) {
  for (const auto& f : faucet_models()) {
    SCOPED_TRACE(f.id);
    Sim s(f);
    ASSERT_NE(s.m, nullptr);
    // Without a push, friction keeps the handle where it is (gravity included).
    for (int i = 0; i < 500; ++i) mj_step(s.m, s.d);
    EXPECT_NEAR(s.q(), f.q_min, 0.02);
    // A 1 N push at the grip point along the tangent, re-aimed every step.
    for (int i = 0; i < 3000; ++i) {
      double t[3], force[3], torque[3] = {0, 0, 0};
      s.tangent(t);
      mju_scl3(force, t, 1.0);
      mju_zero(s.d->qfrc_applied, s.m->nv);
      mj_applyFT(s.m, s.d, force, torque, s.d->site_xpos + 3 * s.grip, s.handle, s.d->qfrc_applied);
      mj_step(s.m, s.d);
    }
    const double target = f.q_min + 0.9 * (f.q_max - f.q_min);
    EXPECT_GT(s.q(), target) << "the push must pass the target angle";
    EXPECT_LT(s.q(), f.q_max + 0.03) << "and stop at the joint limit";
  }
}
