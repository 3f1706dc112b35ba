// PegInsertionSide: the gripper, its relation to the peg, the peg's
// height, and the peg head's position relative to the hole.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "captions/caption_thresholds.h"
#include "captions/fact_rules.h"
#include "captions/task_facts.h"
#include "sim/tasks/peg_insertion.h"

namespace ig::captions {

namespace {

using Vec = std::array<double, 3>;

Vec rotate(const std::array<double, 4>& q, const Vec& v) {
  Vec out{};
  mju_rotVecQuat(out.data(), v.data(), q.data());
  return out;
}

// p in the hole frame (x along the hole into the box, origin on its axis at
// the box's mid-depth; docs/tasks-peg-faucet.md).
Vec in_hole_frame(const FrameState& s, int64_t t, const Vec& p) {
  const Vec o = s.position("box_hole_pose", t);
  std::array<double, 4> q = s.quaternion("box_hole_pose", t), inv{};
  mju_negQuat(inv.data(), q.data());
  return rotate(inv, {p[0] - o[0], p[1] - o[1], p[2] - o[2]});
}

// The box is as deep as the peg is long (2L, sim/tasks/peg_geometry.h), so the
// entrance is at x = -L in the hole frame. measure = how far the head is
// past the entrance (negative: still outside).
Fact hole_fact(const FrameState& s, int64_t t, const Vec& head, const Vec& centre, double L) {
  const Vec hh = in_hole_frame(s, t, head), ch = in_hole_frame(s, t, centre);
  const double R = s.value("box_hole_radius", t);
  const bool in_bore = std::fabs(hh[1]) <= R && std::fabs(hh[2]) <= R;
  const char* v = "far";
  if (in_bore && hh[0] >= sim::PegInsertionSide::kSuccessDepth) v = "half_inserted";  // the task's success test
  else if (in_bore && hh[0] >= -L) v = "partly_inserted";
  else if (std::hypot(hh[1], hh[2]) < sim::PegInsertionSide::kPreInsertDist &&
           std::hypot(ch[1], ch[2]) < sim::PegInsertionSide::kPreInsertDist)
    v = "aligned";  // head and centre on the hole's axis (pre_inserted, without the grasp)
  else if (distance(hh, {-L, 0, 0}) <= kHoleNear) v = "near";
  return {"peg_hole", "peg", "hole", v, hh[0] + L};
}

std::vector<Fact> facts(const FrameState& s, int64_t t) {
  const auto tcp = s.position("tcp_pose", t), c = s.position("peg_pose", t);
  const auto q = s.quaternion("peg_pose", t);
  const double L = s.value("peg_half_size", t, 0), r = s.value("peg_half_size", t, 1);
  const Vec ax = rotate(q, {1, 0, 0}), ay = rotate(q, {0, 1, 0}), az = rotate(q, {0, 0, 1});
  const Vec head = {c[0] + L * ax[0], c[1] + L * ax[1], c[2] + L * ax[2]};
  // The peg box's lowest corner.
  const double bottom = c[2] - (L * std::fabs(ax[2]) + r * std::fabs(ay[2]) + r * std::fabs(az[2]));
  return {{"scene", "", "", "box", 0},
          gripper_fact(s, t),
          relation_fact("peg", s.flag("is_grasped", t), tcp, {c, ax, L, r}),
          height_fact("peg", bottom),
          hole_fact(s, t, head, c, L)};
}

}  // namespace

TaskCaptioning peg_insertion_captioning() {
  return {"PegInsertionSide",
          {"qpos", "tcp_pose", "peg_pose", "peg_half_size", "box_hole_pose", "box_hole_radius"},
          {"is_grasped"},
          facts};
}

}  // namespace ig::captions
