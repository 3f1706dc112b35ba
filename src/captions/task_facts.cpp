#include "captions/task_facts.h"

#include "core/error.h"

namespace ig::captions {

namespace {

const std::vector<TaskCaptioning>& all() {
  static const std::vector<TaskCaptioning> t = {pick_cube_captioning(), stack_cube_captioning(),
                                                peg_insertion_captioning(), turn_faucet_captioning()};
  return t;
}

}  // namespace

std::vector<std::string> captioned_tasks() {
  std::vector<std::string> names;
  for (const auto& c : all()) names.push_back(c.task);
  return names;
}

const TaskCaptioning& task_captioning(const std::string& task, const std::string& where) {
  for (const auto& c : all())
    if (c.task == task) return c;
  std::string known;
  for (const auto& n : captioned_tasks()) known += (known.empty() ? "" : ", ") + n;
  fail(where, "env_info.env_id", "no caption generator for task '" + task + "' (known: " + known + ")");
}

}  // namespace ig::captions
