#include "sim/experts/stack_cube_expert.h"

#include <algorithm>
#include <cmath>

#include "sim/robot/grasp_check.h"

namespace ig::sim {

namespace {
enum Phase { kStart, kAboveA, kAlignedA, kGraspedA, kLiftedA, kAboveB, kAOnB, kReleased };
constexpr double kCube = 2 * StackCube::kHalfSize;  // edge length
}  // namespace

std::vector<std::string> StackCubeExpert::names() {
  return {"start", "above_A", "aligned_A", "grasped_A", "lifted_A", "above_B", "A_on_B", "released"};
}

StackCubeExpert::StackCubeExpert(StackCube& env, const ExpertStyle& style, uint64_t seed)
    : ExpertPolicy(env, style, seed), task_(env) {
  // Keep the open fingers from landing on B when the cubes are close.
  grasp_yaw_ = choose_grasp_yaw(body_yaw(task_.cube_a()), body_pos(task_.cube_a()), body_pos(task_.cube_b()));
}

bool StackCubeExpert::phase_done(int phase) {
  const auto a = body_pos(task_.cube_a()), b = body_pos(task_.cube_b());
  const auto t = tcp();
  if (phase <= kAboveA) grasp_yaw_ = follow_grasp_yaw(grasp_yaw_, body_yaw(task_.cube_a()));
  switch (phase) {
    case kStart:
      return dist(t, {a[0], a[1], a[2] + style_.approach_height}) < 0.01 && std::fabs(yaw_error(grasp_yaw_)) < 0.08;
    case kAboveA:
      if (std::hypot(t[0] - a[0], t[1] - a[1]) < 0.004 && std::fabs(t[2] - a[2]) < 0.005 &&
          std::fabs(yaw_error(grasp_yaw_)) < 0.06) {
        grasp_point_ = t;
        return true;
      }
      return false;
    case kAlignedA:
      if (steps_in_phase() >= 3 + style_.pause_steps &&
          is_grasped(env_.model(), env_.data(), env_.robot(), task_.cube_a(), StackCube::kGraspMaxAngle)) {
        // Clear B's top by at least 2 cm, more for higher styles.
        lift_z_ = b[2] + kCube + 0.02 + style_.lift_height * 0.5;
        return true;
      }
      return false;
    case kGraspedA:
      return a[2] >= lift_z_ - 0.01;
    case kLiftedA:
      // 8 mm over B's centre (on-B allows 33 mm); at the far edge of the
      // workspace the straightened elbow may stop the IK a few mm short.
      return std::hypot(a[0] - b[0], a[1] - b[1]) < 0.008 && a[2] > b[2] + kCube + 0.005;
    case kAboveB:
      if (a[2] - b[2] < kCube + 0.004 && std::hypot(a[0] - b[0], a[1] - b[1]) < 0.012) {
        release_point_ = t;
        return true;
      }
      return false;
    case kAOnB: {
      const mjData* d = env_.data();
      const auto& r = env_.robot();
      bool open = d->qpos[r.qpos_adr[7]] > 0.03 && d->qpos[r.qpos_adr[8]] > 0.03;
      return open && steps_in_phase() >= 2 + style_.pause_steps;
    }
    default:
      return false;
  }
}

void StackCubeExpert::phase_action(int phase, float action[8]) {
  const auto a = body_pos(task_.cube_a()), b = body_pos(task_.cube_b());
  const auto t = tcp();
  // Steer A by the TCP, keeping their current offset; a dropped A (no
  // longer in the hand) is not chased: the hand stops.
  auto carry = [&](const std::array<double, 3>& target) {
    if (dist(t, a) > 0.04) return t;
    return std::array<double, 3>{target[0] + t[0] - a[0], target[1] + t[1] - a[1], target[2] + t[2] - a[2]};
  };
  const double hover = b[2] + kCube + 0.015 + 0.2 * style_.lift_height;
  switch (phase) {
    case kStart:
      move_tcp({a[0], a[1], a[2] + style_.approach_height}, grasp_yaw_, 1.0, true, action);
      break;
    case kAboveA:
      reach_tcp({a[0], a[1], a[2]}, grasp_yaw_, 1.0, false, action, 0.6);
      break;
    case kAlignedA:
      move_tcp(grasp_point_, grasp_yaw_, -1.0, false, action);
      break;
    case kGraspedA:
      move_tcp(carry({grasp_point_[0], grasp_point_[1], lift_z_}), grasp_yaw_, -1.0, false, action, 0.7);
      break;
    case kLiftedA: {
      std::array<double, 3> target = {b[0], b[1], std::max(hover, a[2])};
      if (style_.via_height > 0 && !via_passed_) {
        // A high via-point halfway between A's start and B.
        std::array<double, 3> via = {(grasp_point_[0] + b[0]) / 2, (grasp_point_[1] + b[1]) / 2,
                                     std::min(style_.via_height, 0.2)};
        if (dist(a, via) < 0.03 || std::hypot(a[0] - b[0], a[1] - b[1]) < 0.03) via_passed_ = true;
        else target = via;
      }
      // Near B, come down to the hover height only once over it.
      if (std::hypot(a[0] - b[0], a[1] - b[1]) < 0.02) target[2] = hover;
      reach_tcp(carry(target), grasp_yaw_, -1.0, std::hypot(a[0] - b[0], a[1] - b[1]) > 0.03, action);
      break;
    }
    case kAboveB:
      // Lower A until it just touches B (slowly, no noise).
      reach_tcp(carry({b[0], b[1], b[2] + kCube + 0.001}), grasp_yaw_, -1.0, false, action, 0.3);
      break;
    case kAOnB:
      move_tcp(release_point_, grasp_yaw_, 1.0, false, action);
      break;
    default:  // released: retreat straight up, fingers open
      move_tcp({release_point_[0], release_point_[1], release_point_[2] + 0.08}, grasp_yaw_, 1.0, false, action,
               0.5);
      break;
  }
}

}  // namespace ig::sim
