#pragma once
// How long and how fast a policy trains.
//
// The learning rate is the reference's: linear warm-up from 0 over
// `warmup` steps, then cosine from 1 towards 0 over the remaining steps,
// floored at `floor` (0.1: the floor takes over at ~80 % of training).
// Step i (0-based) uses multiplier(i), as torch's LambdaLR applies it.
//
// Named schedules (docs/policy.md, "CPU schedule"): the reference's 1.6M
// iterations of batch 256 are months on 2 CPU cores, so shorter schedules
// are named and recorded with every checkpoint; none is chosen silently.
#include <cstdint>
#include <string>
#include <vector>

namespace ig::policy {

double lr_multiplier(int64_t step, int64_t warmup, int64_t total, double floor);

struct TrainingSchedule {
  std::string name;
  int64_t steps = 0, batch = 0, warmup = 0, checkpoint_every = 0;
  std::string description;
};

std::vector<TrainingSchedule> training_schedules();
// Throws ig::Error naming --schedule and listing the known names.
const TrainingSchedule& training_schedule(const std::string& name);

}  // namespace ig::policy
