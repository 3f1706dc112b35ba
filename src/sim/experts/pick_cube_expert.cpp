#include "sim/experts/pick_cube_expert.h"

#include <algorithm>
#include <cmath>

#include "sim/robot/grasp_check.h"

namespace ig::sim {

namespace {
enum Phase { kStart, kAboveCube, kAligned, kGrasped, kLifted, kAtGoal };
}

std::vector<std::string> PickCubeExpert::names() {
  return {"start", "above_cube", "aligned", "grasped", "lifted", "at_goal"};
}

PickCubeExpert::PickCubeExpert(PickCube& env, const ExpertStyle& style, uint64_t seed)
    : ExpertPolicy(env, style, seed), task_(env) {
  grasp_yaw_ = choose_grasp_yaw(body_yaw(task_.cube_body()));
}

std::array<double, 3> PickCubeExpert::carry_target() {
  auto goal = task_.goal();
  auto obj = body_pos(task_.cube_body());
  if (style_.via_height > 0 && !via_passed_) {
    // Via-point: halfway over, at least via_height high.
    std::array<double, 3> via = {(obj[0] + goal[0]) / 2, (obj[1] + goal[1]) / 2,
                                 std::max(style_.via_height, goal[2])};
    if (dist(obj, via) < 0.03 || std::hypot(obj[0] - goal[0], obj[1] - goal[1]) < 0.03) via_passed_ = true;
    else return via;
  }
  return goal;
}

bool PickCubeExpert::phase_done(int phase) {
  const auto cube = body_pos(task_.cube_body());
  const auto t = tcp();
  // Follow the cube's yaw until the fingers close on it; then keep the hand's.
  if (phase <= kAboveCube) grasp_yaw_ = follow_grasp_yaw(grasp_yaw_, body_yaw(task_.cube_body()));
  switch (phase) {
    case kStart: {
      std::array<double, 3> above = {cube[0], cube[1], cube[2] + style_.approach_height};
      return dist(t, above) < 0.01 && std::fabs(yaw_error(grasp_yaw_)) < 0.08;
    }
    case kAboveCube:
      if (std::hypot(t[0] - cube[0], t[1] - cube[1]) < 0.004 && std::fabs(t[2] - cube[2]) < 0.005 &&
          std::fabs(yaw_error(grasp_yaw_)) < 0.06) {
        grasp_point_ = t;
        return true;
      }
      return false;
    case kAligned:
      if (steps_in_phase() >= 3 + style_.pause_steps &&
          is_grasped(env_.model(), env_.data(), env_.robot(), task_.cube_body(), PickCube::kGraspMaxAngle)) {
        lift_z_ = cube[2] + style_.lift_height;
        return true;
      }
      return false;
    case kGrasped:
      return cube[2] >= lift_z_ - 0.01;
    case kLifted: {
      const bool via_done = style_.via_height <= 0 || via_passed_;
      return via_done && dist(cube, task_.goal()) < 0.008;
    }
    default:
      return false;
  }
}

void PickCubeExpert::phase_action(int phase, float action[8]) {
  const auto cube = body_pos(task_.cube_body());
  const auto t = tcp();
  // While carrying, steer the cube: the TCP target keeps the current
  // TCP-to-cube offset (the cube may sit a little off-centre in the hand).
  // A cube no longer in the hand (dropped) is not chased: the hand stops.
  auto carry = [&](const std::array<double, 3>& obj_target) {
    if (dist(t, cube) > 0.04) return t;
    return std::array<double, 3>{obj_target[0] + t[0] - cube[0], obj_target[1] + t[1] - cube[1],
                                 obj_target[2] + t[2] - cube[2]};
  };
  switch (phase) {
    case kStart:
      move_tcp({cube[0], cube[1], cube[2] + style_.approach_height}, grasp_yaw_, 1.0, true, action);
      break;
    case kAboveCube:
      reach_tcp({cube[0], cube[1], cube[2]}, grasp_yaw_, 1.0, false, action, 0.6);
      break;
    case kAligned:
      move_tcp(grasp_point_, grasp_yaw_, -1.0, false, action);
      break;
    case kGrasped:
      move_tcp(carry({grasp_point_[0], grasp_point_[1], lift_z_}), grasp_yaw_, -1.0, false, action, 0.7);
      break;
    case kLifted:
      move_tcp(carry(carry_target()), grasp_yaw_, -1.0, true, action);
      break;
    default:  // at_goal: hold the cube at the goal, without noise, until static
      move_tcp(carry(task_.goal()), grasp_yaw_, -1.0, false, action, 0.3);
      break;
  }
}

}  // namespace ig::sim
