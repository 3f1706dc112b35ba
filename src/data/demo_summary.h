#pragma once
// What `demos info` prints: a summary of one demo file, as JSON (the
// `--json` output) and as text lines.
#include <nlohmann/json.hpp>
#include <string>

#include "data/demo_file.h"

namespace ig {

// {file, env_id, task, episodes, length {min, median, max}, obs_dim,
//  action_dim, state_dim (each a number, or a list if episodes differ),
//  styles {name: count}, flags {name: {episodes, true_at_end}},
//  success_at_end, phases [names] | null, phase_steps (episodes with phases),
//  frames null | {cameras {name: {height, width, frames, bytes, bytes_per_frame}}},
//  generation (the generator's success rates, when the file has them)}
nlohmann::json summarize_demos(const DemoReader& r);

// Human-readable lines of the same summary.
std::string format_demo_summary(const nlohmann::json& s);

}  // namespace ig
