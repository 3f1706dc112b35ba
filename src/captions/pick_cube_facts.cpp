// PickCube: the gripper, the red cube (relation, height) and the cube's
// distance to the green goal marker.
#include "captions/caption_thresholds.h"
#include "captions/fact_rules.h"
#include "captions/task_facts.h"
#include "sim/tasks/pick_cube.h"

namespace ig::captions {

namespace {

std::vector<Fact> facts(const FrameState& s, int64_t t) {
  const double h = sim::PickCube::kHalfSize;
  const auto tcp = s.position("tcp_pose", t), cube = s.position("obj_pose", t), goal = s.position("goal_pos", t);
  const double to_goal = distance(cube, goal);
  const char* at_goal = to_goal <= sim::PickCube::kGoalThresh ? "at" : to_goal <= kGoalNear ? "near" : "away";
  return {{"scene", "", "", "table", 0},
          gripper_fact(s, t),
          relation_fact("cube", s.flag("is_grasped", t), tcp, {cube, {1, 0, 0}, 0, h}),
          height_fact("cube", cube[2] - h),
          {"goal", "cube", "goal", at_goal, to_goal}};
}

}  // namespace

TaskCaptioning pick_cube_captioning() {
  return {"PickCube", {"qpos", "tcp_pose", "obj_pose", "goal_pos"}, {"is_grasped"}, facts};
}

}  // namespace ig::captions
