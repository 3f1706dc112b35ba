// Peg and box-with-hole geometry, checked on its own numbers and in plain
// MuJoCo scenes (no robot): the hole is a real cavity that an aligned peg
// enters through contact and a misaligned or oversized one cannot.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/error.h"
#include "sim/world/mujoco_model.h"
#include "sim/tasks/peg_geometry.h"

using namespace ig::sim;

namespace {

// A gravity-free scene with the box at the origin (hole along +x, entrance at
// x = -L) and the peg lying on the hole's axis line, offset by `dy` in y,
// its head `gap` before the entrance.
std::string scene(const PegSize& box_size, const PegSize& peg_size, std::array<double, 2> center, double dy,
                  double gap) {
  const double L = box_size.half_length;
  const double peg_x = -L - gap - peg_size.half_length;
  return std::string("<mujoco><compiler angle=\"radian\"/><option timestep=\"0.002\" gravity=\"0 0 0\"/>"
                     "<worldbody>") +
         box_with_hole_mjcf(box_size, center, {0, 0, 0}, {1, 0, 0, 0}) +
         peg_body_mjcf(peg_size, {peg_x, center[0] + dy, center[1]}, {1, 0, 0, 0}) + "</worldbody></mujoco>";
}

// Pushes the peg along +x at 5 cm/s (a force servo on its x velocity, 5 N at
// most) for `seconds` and returns the peg head's x in the hole frame.
double push_peg(const std::string& xml, double seconds) {
  const ModelPtr model = load_model_from_xml(xml, "peg scene");
  const DataPtr data(mj_makeData(model.get()));
  mjModel* m = model.get();
  mjData* d = data.get();
  const int peg = mj_name2id(m, mjOBJ_BODY, "peg");
  const int head = mj_name2id(m, mjOBJ_SITE, "peg_head");
  const int hole = mj_name2id(m, mjOBJ_SITE, "box_hole");
  for (int i = 0; i < static_cast<int>(seconds / m->opt.timestep); ++i) {
    mju_zero(d->xfrc_applied + 6 * peg, 6);
    const double vx = d->qvel[m->jnt_dofadr[m->body_jntadr[peg]]];  // free joint: world linear velocity first
    d->xfrc_applied[6 * peg + 0] = std::clamp(20.0 * (0.05 - vx), -5.0, 5.0);
    mj_step(m, d);
  }
  mj_forward(m, d);
  // Box frame is the world frame here (identity pose), so only translate.
  const double x = d->site_xpos[3 * head] - d->site_xpos[3 * hole];
  return x;
}

}  // namespace

TEST(PegGeometry, WallsBoundExactlyTheHole) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const double inner = 0.02, outer = 0.1, depth = 0.1;
    const std::array<double, 2> c{0.5 * (outer - 0.017) * u(rng), 0.5 * (outer - 0.017) * u(rng)};
    const auto parts = box_with_hole_parts(inner, outer, depth, c);
    ASSERT_EQ(parts.size(), 4u);
    // +y wall: from c_y + inner to outer; -y wall: from -outer to c_y - inner.
    EXPECT_NEAR(parts[0].pos[1] - parts[0].half_size[1], c[0] + inner, 1e-12);
    EXPECT_NEAR(parts[0].pos[1] + parts[0].half_size[1], outer, 1e-12);
    EXPECT_NEAR(parts[1].pos[1] + parts[1].half_size[1], c[0] - inner, 1e-12);
    EXPECT_NEAR(parts[1].pos[1] - parts[1].half_size[1], -outer, 1e-12);
    EXPECT_NEAR(parts[2].pos[2] - parts[2].half_size[2], c[1] + inner, 1e-12);
    EXPECT_NEAR(parts[3].pos[2] + parts[3].half_size[2], c[1] - inner, 1e-12);
    for (const auto& p : parts) {
      EXPECT_NEAR(p.half_size[0], depth, 1e-12);
      for (double h : p.half_size) EXPECT_GT(h, 0);
    }
  }
}

TEST(PegGeometry, ImpossibleSizesAreOneLineErrors) {
  auto message = [](PegSize s) {
    try {
      validate_peg_size(s, "reset_kwargs");
    } catch (const ig::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message({0.1, 0.02, 0.003}), "");
  EXPECT_EQ(message({0.075, 0.025, 0.003}), "");  // the training range's corners are fine
  const std::string fat = message({0.05, 0.05, 0.003});
  EXPECT_NE(fat.find("reset_kwargs: peg_radius"), std::string::npos) << fat;
  const std::string thin_walls = message({0.04, 0.034, 0.003});
  EXPECT_NE(thin_walls.find("peg_radius"), std::string::npos) << thin_walls;
  EXPECT_NE(message({0.5, 0.02, 0.003}).find("peg_half_length: 0.5 is outside the physical bounds"), std::string::npos);
  EXPECT_NE(message({0.1, -0.01, 0.003}).find("peg_radius"), std::string::npos);
  EXPECT_NE(message({0.1, NAN, 0.003}).find("peg_radius"), std::string::npos);
  EXPECT_NE(message({0.1, 0.02, 0.0}).find("hole_clearance"), std::string::npos);
  EXPECT_EQ(message({0.1, 0.02, 0.0}).find('\n'), std::string::npos);
}

TEST(PegGeometry, PegModelHasItsSizeMassAndHead) {
  const PegSize s{0.1, 0.02, 0.003};
  const ModelPtr model = load_model_from_xml(std::string("<mujoco><compiler angle=\"radian\"/><worldbody>") +
                                                 peg_body_mjcf(s, {0, 0, 0.02}, {1, 0, 0, 0}) + "</worldbody></mujoco>",
                                             "peg model");
  const mjModel* m = model.get();
  const int peg = mj_name2id(m, mjOBJ_BODY, "peg");
  // Density 1000 over the collision box 2L x 2r x 2r; visual halves add nothing.
  EXPECT_NEAR(m->body_mass[peg], 1000 * 8 * 0.1 * 0.02 * 0.02, 1e-9);
  const int head = mj_name2id(m, mjOBJ_SITE, "peg_head");
  EXPECT_NEAR(m->site_pos[3 * head], 0.1, 1e-12);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "peg_head"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "peg_tail"), 0);
}

TEST(PegGeometry, AlignedPegEntersTheCavityThroughContact) {
  const PegSize s{0.1, 0.02, 0.003};
  const std::array<double, 2> c{0.02, -0.015};
  // Head starts 1 cm before the entrance, i.e. at x = -L - 0.01 in the hole frame.
  // 3 s at 5 cm/s: 15 cm of travel, head from -0.11 to about +0.04.
  const double x = push_peg(scene(s, s, c, 0.0, 0.01), 3.0);
  EXPECT_GE(x, -0.015) << "an aligned peg must reach the success depth";
  EXPECT_NEAR(x, -0.11 + 0.15, 0.02);
  // 2 mm off the axis is inside the 3 mm clearance: it still goes in.
  EXPECT_GE(push_peg(scene(s, s, c, 0.002, 0.01), 3.0), -0.015);
}

TEST(PegGeometry, MisalignedPegIsStoppedByTheWalls) {
  const PegSize s{0.1, 0.02, 0.003};
  const std::array<double, 2> c{0.0, 0.0};
  // 1.5 radii off the axis: the head hits the wall face around the hole.
  const double x = push_peg(scene(s, s, c, 1.5 * s.radius, 0.01), 1.0);
  EXPECT_LT(x, -s.half_length + 0.002) << "the box is solid outside the hole";
}

TEST(PegGeometry, OversizedPegDoesNotFit) {
  const PegSize box{0.1, 0.02, 0.003};
  PegSize fat = box;
  fat.radius = box.hole_radius() + 0.002;  // wider than the hole
  const double x = push_peg(scene(box, fat, {0, 0}, 0.0, 0.01), 1.0);
  EXPECT_LT(x, -box.half_length + 0.002);
}
