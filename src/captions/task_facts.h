#pragma once
// Which facts each task's frames carry, and what state they are read from.
// One file per task (<task>_facts.cpp); this is the list.
#include <string>
#include <vector>

#include "captions/caption_fact.h"
#include "captions/frame_state.h"

namespace ig::captions {

struct TaskCaptioning {
  std::string task;                     // "PickCube", ...
  std::vector<std::string> obs_fields;  // observation fields read (data/obs_layout.h names)
  std::vector<std::string> flags;       // infos/<flag> read (grasp or contact)
  // Every fact of observation t, in a fixed order (the caption writer
  // shuffles them).
  std::vector<Fact> (*facts)(const FrameState& s, int64_t t);
};

TaskCaptioning pick_cube_captioning();
TaskCaptioning stack_cube_captioning();
TaskCaptioning peg_insertion_captioning();
TaskCaptioning turn_faucet_captioning();

// The task's captioning; unknown task -> ig::Error naming `where`, the
// field env_info.env_id and the tasks known.
const TaskCaptioning& task_captioning(const std::string& task, const std::string& where);
std::vector<std::string> captioned_tasks();

}  // namespace ig::captions
