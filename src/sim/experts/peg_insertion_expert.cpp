#include "sim/experts/peg_insertion_expert.h"

#include <algorithm>
#include <cmath>

#include "sim/robot/diff_ik.h"
#include "sim/robot/grasp_check.h"
#include "sim/robot/pd_joint_delta_pos.h"

namespace ig::sim {

namespace {
enum Phase { kStart, kAbovePeg, kAligned, kGrasped, kTipAligned, kInserted };
constexpr double kInsertedDepth = 0.01;  // head past the entrance for "inserted"
constexpr double kFinalHeadX = 0.01;     // push the head to this hole-frame x (success at -0.015)
}  // namespace

std::vector<std::string> PegInsertionExpert::names() {
  return {"start", "above_peg", "aligned", "grasped", "tip_aligned", "inserted"};
}

PegInsertionExpert::PegInsertionExpert(PegInsertionSide& env, const ExpertStyle& style, uint64_t seed)
    : ExpertPolicy(env, style, seed), task_(env) {
  const double L = task_.size().half_length;
  // Grasp behind the centre, far enough back that fingers and palm stay
  // outside the box when the head is half-way in, yet on the peg.
  grasp_back_ = std::min(std::max(0.05, 0.5 * L), L - 0.012);
  // Styles differ in how far before the entrance they line up.
  pre_gap_ = 0.015 + 0.25 * style.approach_height;
  // Hand x along the peg (fingers close across it): two yaws, pi apart.
  const auto a = peg_axis();
  const double peg_yaw = std::atan2(a[1], a[0]);
  const double now = hand_yaw(env_.data(), env_.robot());
  const double q7 = env_.data()->qpos[env_.robot().qpos_adr[6]];
  // The hand turns by the peg-to-hole yaw later; joint 7 must afford both turns.
  const auto hole = task_.hole_pose();
  const double hole_yaw = 2 * std::atan2(hole[6], hole[3]);
  const double later = wrap_angle(hole_yaw - peg_yaw);
  std::vector<std::pair<double, double>> cands;
  for (int k = 0; k < 2; ++k) {
    const double yaw = wrap_angle(peg_yaw + k * M_PI), d = wrap_angle(yaw - now);
    if (std::fabs(q7 - d) > 2.7 || std::fabs(q7 - d - later) > 2.7) continue;
    cands.push_back({std::fabs(d), yaw});
  }
  std::sort(cands.begin(), cands.end());
  grasp_yaw_ = cands.empty() ? wrap_angle(peg_yaw) : cands[std::min<size_t>(style.yaw_rank, cands.size() - 1)].second;
}

std::array<double, 3> PegInsertionExpert::peg_axis() const {
  const mjtNum* R = env_.data()->xmat + 9 * task_.peg_body();
  return {R[0], R[3], R[6]};
}

std::array<double, 3> PegInsertionExpert::grasp_target() const {
  const auto p = task_.peg_pose();
  const auto a = peg_axis();
  return {p[0] - grasp_back_ * a[0], p[1] - grasp_back_ * a[1], std::max(p[2], 0.014)};
}

std::array<double, 3> PegInsertionExpert::head_in_hole() const { return task_.in_hole_frame(task_.peg_head_pos()); }
std::array<double, 3> PegInsertionExpert::centre_in_hole() const {
  const auto p = task_.peg_pose();
  return task_.in_hole_frame({p[0], p[1], p[2]});
}

void PegInsertionExpert::steer_peg(const std::array<double, 3>& head_target, double max_lin, float action[8]) {
  const mjData* d = env_.data();
  const auto hole = task_.hole_pose();
  // The rotation taking the peg's axis onto the hole's x axis (shortest way).
  mjtNum hq[4] = {hole[3], hole[4], hole[5], hole[6]}, hx[3], ex[3] = {1, 0, 0};
  mju_rotVecQuat(hx, ex, hq);
  const auto a = peg_axis();
  mjtNum pa[3] = {a[0], a[1], a[2]}, axis[3];
  mju_cross(axis, pa, hx);
  const double s = mju_normalize3(axis), c = mju_dot3(pa, hx);
  mjtNum qc[4] = {1, 0, 0, 0};
  if (s > 1e-9) mju_axisAngle2Quat(qc, axis, std::atan2(s, c));
  // Hand target orientation and the TCP that carries the head to its target
  // under that rotation (the peg moves rigidly with the hand).
  mjtNum hand[4], hand_t[4];
  mju_copy4(hand, d->xquat + 4 * env_.robot().hand_body);
  mju_mulQuat(hand_t, qc, hand);
  const auto t = tcp();
  const auto head = task_.peg_head_pos();
  mjtNum rel[3] = {head[0] - t[0], head[1] - t[1], head[2] - t[2]}, rel_t[3];
  mju_rotVecQuat(rel_t, rel, qc);
  mjtNum head_w[3], local[3] = {head_target[0], head_target[1], head_target[2]};
  mju_rotVecQuat(head_w, local, hq);
  double target[3];
  for (int k = 0; k < 3; ++k) target[k] = hole[k] + head_w[k] - rel_t[k];
  IkLimits lim;
  lim.max_lin = max_lin;
  lim.max_ang = 0.08;
  auto dq = ik_step(env_.model(), d, env_.robot(), target, hand_t, lim);
  double peak = 0;
  for (double v : dq) peak = std::max(peak, std::fabs(v) / PdJointDeltaPos::kArmDelta);
  const double scale = peak > 1.0 ? 1.0 / peak : 1.0;
  for (int i = 0; i < 7; ++i) action[i] = static_cast<float>(std::clamp(dq[i] / PdJointDeltaPos::kArmDelta * scale, -1.0, 1.0));
  action[7] = -1.0f;  // keep squeezing
}

bool PegInsertionExpert::phase_done(int phase) {
  const auto t = tcp();
  const double L = task_.size().half_length;
  switch (phase) {
    case kStart: {
      auto g = grasp_target();
      g[2] += style_.approach_height;
      return dist(t, g) < 0.01 && std::fabs(yaw_error(grasp_yaw_)) < 0.06;
    }
    case kAbovePeg: {
      const auto g = grasp_target();
      return std::hypot(t[0] - g[0], t[1] - g[1]) < 0.004 && std::fabs(t[2] - g[2]) < 0.004 &&
             std::fabs(yaw_error(grasp_yaw_)) < 0.05;
    }
    case kAligned:
      if (steps_in_phase() >= 3 + style_.pause_steps &&
          is_grasped(env_.model(), env_.data(), env_.robot(), task_.peg_body(), PegInsertionSide::kGraspMaxAngle)) {
        const auto hole = task_.hole_pose();
        lift_z_ = hole[2] + 0.03;
        return true;
      }
      return false;
    case kGrasped: {
      const auto h = head_in_hole(), c = centre_in_hole();
      return lifted_ && std::fabs(h[0] - (-L - pre_gap_)) < 0.004 && std::hypot(h[1], h[2]) < 0.0015 &&
             std::hypot(c[1], c[2]) < 0.0015;
    }
    case kTipAligned:
      return head_in_hole()[0] >= -L + kInsertedDepth;
    default:
      return false;
  }
}

void PegInsertionExpert::phase_action(int phase, float action[8]) {
  const double L = task_.size().half_length;
  switch (phase) {
    case kStart: {
      auto g = grasp_target();
      g[2] += style_.approach_height;
      move_tcp(g, grasp_yaw_, 1.0, true, action);
      break;
    }
    case kAbovePeg:
      move_tcp(grasp_target(), grasp_yaw_, 1.0, false, action, 0.6);
      break;
    case kAligned: {
      move_tcp(tcp(), grasp_yaw_, -1.0, false, action, 0.3);
      break;
    }
    case kGrasped: {
      // Lift first (clear of the table and the box), then line up in front
      // of the entrance; the approach slows as the head gets close.
      const auto p = task_.peg_pose();
      if (!lifted_ && p[2] < lift_z_ - 0.01 && p[2] < task_.size().radius + 0.05) {
        const auto t = tcp();
        move_tcp({t[0], t[1], t[2] + 0.05}, hand_yaw(env_.data(), env_.robot()), -1.0, false, action, 0.8);
        break;
      }
      lifted_ = true;
      const auto h = head_in_hole();
      const double far = std::hypot(h[0] + L + pre_gap_, std::hypot(h[1], h[2]));
      // Far away: come in a bit off the axis line (further back), then on it.
      const double back = far > 0.05 ? 0.03 : 0.0;
      steer_peg({-L - pre_gap_ - back, 0, 0}, std::clamp(0.5 * far, 0.002, style_.speed), action);
      break;
    }
    default: {
      // Slow final approach along the axis, correcting y-z every step.
      const auto h = head_in_hole();
      steer_peg({std::min(h[0] + 0.006, kFinalHeadX), 0, 0}, 0.004, action);
      break;
    }
  }
}

}  // namespace ig::sim
