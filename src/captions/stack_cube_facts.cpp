// StackCube: the gripper, its relation to both cubes, the red cube's
// height, and where the red cube is relative to the green one.
#include <cmath>

#include "captions/fact_rules.h"
#include "captions/task_facts.h"
#include "sim/tasks/stack_cube.h"

namespace ig::captions {

namespace {

using sim::StackCube;

// on: the task's own test (sim/tasks/stack_cube.cpp: A within kXyThresh of B
// horizontally and one cube height above it, within kZThresh); over:
// horizontally there but higher; apart otherwise. measure = the
// horizontal distance.
Fact stack_fact(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const double xy = std::hypot(a[0] - b[0], a[1] - b[1]), dz = a[2] - b[2] - 2 * StackCube::kHalfSize;
  const char* v = "apart";
  if (xy <= StackCube::kXyThresh && std::fabs(dz) <= StackCube::kZThresh) v = "on";
  else if (xy <= StackCube::kXyThresh && dz > StackCube::kZThresh) v = "over";
  return {"stack", "cubeA", "cubeB", v, xy};
}

std::vector<Fact> facts(const FrameState& s, int64_t t) {
  const double h = StackCube::kHalfSize;
  const auto tcp = s.position("tcp_pose", t), a = s.position("cubeA_pose", t), b = s.position("cubeB_pose", t);
  return {{"scene", "", "", "table", 0},
          gripper_fact(s, t),
          relation_fact("cubeA", s.flag("is_cubeA_grasped", t), tcp, {a, {1, 0, 0}, 0, h}),
          relation_fact("cubeB", false, tcp, {b, {1, 0, 0}, 0, h}),
          height_fact("cubeA", a[2] - h),
          stack_fact(a, b)};
}

}  // namespace

TaskCaptioning stack_cube_captioning() {
  return {"StackCube", {"qpos", "tcp_pose", "cubeA_pose", "cubeB_pose"}, {"is_cubeA_grasped"}, facts};
}

}  // namespace ig::captions
