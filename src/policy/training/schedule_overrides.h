#pragma once
// What a run set away from its named schedule: the hyperparameters that make
// two runs of one schedule and keys source different experiments (a
// `--key-loss-weight 0` ablation is not another seed of the default run), so
// `policy table` never pools them. Each is "<flag> <value>", the flag as
// `policy train` spells it without its dashes ("key-loss-weight 0",
// "steps 4000"). Compared with: the schedule's steps, batch and warm-up (not
// compared when the schedule is unknown or empty: checkpoints from before
// schedules were recorded), PolicyConfig's defaults for everything else, and
// PolicyTrainOptions' --num-demos. Data dimensions (state, action, keys,
// position rows) are facts of the demos, not choices, and fields the arch
// does not use (BC widths for a transformer, key-state fields for DT) never count.
#include <cstdint>
#include <string>
#include <vector>

#include "policy/policy_config.h"

namespace ig::policy {

std::vector<std::string> schedule_overrides(const PolicyConfig& config, const std::string& schedule,
                                            int64_t num_demos);

}  // namespace ig::policy
