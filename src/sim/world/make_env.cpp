// The task registry behind make_env (sim/world/env.h).
#include "core/error.h"
#include "sim/world/env.h"
#include "sim/tasks/peg_insertion.h"
#include "sim/tasks/pick_cube.h"
#include "sim/tasks/stack_cube.h"
#include "sim/tasks/turn_faucet.h"

namespace ig::sim {

std::vector<std::string> task_names() { return {"PickCube", "StackCube", "PegInsertionSide", "TurnFaucet"}; }

std::unique_ptr<Env> make_env(const std::string& task) {
  if (task == "PickCube") return std::make_unique<PickCube>();
  if (task == "StackCube") return std::make_unique<StackCube>();
  if (task == "PegInsertionSide") return std::make_unique<PegInsertionSide>();
  if (task == "TurnFaucet") return std::make_unique<TurnFaucet>();
  std::string known;
  for (const auto& t : task_names()) known += (known.empty() ? "" : ", ") + t;
  fail("task", "unknown task '" + task + "' (known: " + known + ")");
}

}  // namespace ig::sim
