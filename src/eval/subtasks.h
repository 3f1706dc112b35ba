#pragma once
// What a rollout counts, per task: the success flag and the sub-task flags
// the paper reports (policy.md, Evaluation), each true if the task's flag
// was true at any step:
//   PickCube          grasp (is_grasped)
//   StackCube         grasp (is_cubeA_grasped), a_on_b (is_cubeA_on_cubeB)
//   PegInsertionSide  grasp (is_grasped), align (pre_inserted), insert (success)
//   TurnFaucet        contact (is_contacted)
#include <string>
#include <utility>
#include <vector>

namespace ig::eval {

struct Subtask {
  std::string name;  // as reported
  std::string flag;  // the environment's flag
};

// Throws ig::Error naming the task if it has no entry.
const std::vector<Subtask>& subtasks(const std::string& task);

}  // namespace ig::eval
