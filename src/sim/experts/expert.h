#pragma once
// Scripted experts: solve a task through explicit phases with differential
// IK on MuJoCo's Jacobians, emitting pd_joint_delta_pos actions, and record
// the whole episode in ManiSkill2's layout (docs/sim.md, docs/formats.md).
// Several styles per task (approach height, speed, pauses, grasp yaw,
// via-points, seeded action noise) so demonstrations are diverse.
//
// Thread safety: every run_expert call builds its own Env, so threads may
// call it concurrently.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/episode.h"
#include "sim/world/env.h"

namespace ig::sim {

// Style names of a task's expert (>= 3); unknown task -> ig::Error.
std::vector<std::string> expert_styles(const std::string& task);
// Phase names of a task's expert, in order; episode.phase[t] indexes them.
// Phase 0 is "start"; every later phase is named for the state the expert
// has just achieved when it enters it, so `enter:<name>` (docs/formats.md)
// is the first observation where that state holds. PickCube: start,
// above_cube, aligned, grasped, lifted, at_goal. StackCube: start, above_A,
// aligned_A, grasped_A, lifted_A, above_B, A_on_B, released.
std::vector<std::string> expert_phases(const std::string& task);

struct ExpertRun {
  ig::Episode episode;
  bool success = false;
};

// reset(seed, reset_kwargs), run the style's expert until success (plus a
// few settling steps) or the step limit, recording into an ig::Episode:
// actions [T,8], obs [T+1,D], env_states [T+1,E], success [T], flags
// (ManiSkill2 info after each step), phase [T], style, episode_seed,
// reset_kwargs ({"seed": seed, ...}), info (final flags + elapsed_steps).
// With render != nullptr also frames [T+1,H,W,3].
ExpertRun run_expert(const std::string& task, const std::string& style, uint64_t seed,
                     const nlohmann::json& reset_kwargs = nlohmann::json::object(),
                     const RenderOptions* render = nullptr);

// env_info for the demo JSON: env_id, max_episode_steps, env_kwargs
// {obs_mode: "state", control_mode: "pd_joint_delta_pos"}, expert_phases,
// expert_styles, obs_dim.
nlohmann::json env_info(const std::string& task);

}  // namespace ig::sim
