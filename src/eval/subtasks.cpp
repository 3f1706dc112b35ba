#include "eval/subtasks.h"

#include <map>

#include "core/error.h"

namespace ig::eval {

const std::vector<Subtask>& subtasks(const std::string& task) {
  static const std::map<std::string, std::vector<Subtask>> table = {
      {"PickCube", {{"grasp", "is_grasped"}}},
      {"StackCube", {{"grasp", "is_cubeA_grasped"}, {"a_on_b", "is_cubeA_on_cubeB"}}},
      {"PegInsertionSide", {{"grasp", "is_grasped"}, {"align", "pre_inserted"}, {"insert", "success"}}},
      {"TurnFaucet", {{"contact", "is_contacted"}}},
  };
  const auto it = table.find(task);
  if (it == table.end())
    fail("task", "no rollout metrics for task '" + task + "' (PickCube, StackCube, PegInsertionSide, TurnFaucet)");
  return it->second;
}

}  // namespace ig::eval
