#include "policy/training/training_schedule.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ig::policy {

double lr_multiplier(int64_t step, int64_t warmup, int64_t total, double floor) {
  if (step <= warmup) return warmup > 0 ? static_cast<double>(step) / static_cast<double>(warmup) : 1.0;
  const double progress = static_cast<double>(step - warmup) / static_cast<double>(std::max<int64_t>(1, total - warmup));
  return std::max(floor, 0.5 * (1.0 + std::cos(M_PI * progress)));
}

std::vector<TrainingSchedule> training_schedules() {
  return {
      {"reference", 1600000, 256, 1000, 100000,
       "the reference CoTPC scripts: 1.6M iterations of batch 256 (months on 2 CPU cores)"},
      {"cpu", 8000, 64, 400, 1000,
       "the documented CPU schedule (docs/policy.md): 8000 iterations of batch 64, warm-up 400"},
      {"cpu-long", 16000, 64, 800, 1000,
       "twice the CPU schedule, for PegInsertionSide's longer demos (docs/policy.md): 16000 iterations of batch 64"},
      {"cpu-short", 2000, 64, 100, 500,
       "a quarter of the CPU schedule, for learning curves and quick comparisons"},
      {"demo", 600, 32, 50, 300, "make demo: 600 iterations of batch 32 (minutes; a smoke run, not a result)"},
  };
}

const TrainingSchedule& training_schedule(const std::string& name) {
  static const auto all = training_schedules();
  for (const auto& s : all)
    if (s.name == name) return s;
  std::string known;
  for (const auto& s : all) known += (known.empty() ? "" : ", ") + s.name;
  fail("--schedule", "unknown schedule '" + name + "'; one of " + known);
}

}  // namespace ig::policy
