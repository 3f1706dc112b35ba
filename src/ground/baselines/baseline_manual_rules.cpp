// Manual rules: CoTPC's hand-written key states from the simulator's
// privileged flags (docs/method.md §4), one short list per task:
//   PickCube          first grasp, final
//   StackCube         first grasp of A, A on B just before release, final
//   PegInsertionSide  first grasp, first pre-inserted, final
//   TurnFaucet        first contact with the handle, final
// The rules know nothing of the concept spec, so their frames are assigned
// to the K concepts in order (assign_in_order), like AWE's waypoints.
#include <algorithm>

#include "core/error.h"
#include "data/key_events.h"
#include "ground/baselines/baselines.h"

namespace ig {

namespace {

const std::vector<uint8_t>& flag(const Episode& ep, const std::string& name, const std::string& where) {
  const auto f = ep.flags.find(name);
  if (f == ep.flags.end())
    fail(where, "episode " + std::to_string(ep.episode_id) + ": infos/" + name,
         "manual rules need this flag; the episode does not record it");
  return f->second;
}

// StackCube: the last obs where A is on B while still grasped (just before
// the release); if never both, the first obs where A is on B.
int64_t a_on_b_before_release(const Episode& ep, const std::vector<std::string>& phases, const std::string& where) {
  const auto& on = flag(ep, "is_cubeA_on_cubeB", where);
  const auto& held = flag(ep, "is_cubeA_grasped", where);
  for (int64_t t = static_cast<int64_t>(on.size()) - 1; t >= 0; --t)
    if (on[t] && held[t]) return t + 1;
  return resolve_key_event(ep, phases, "first:is_cubeA_on_cubeB", where);
}

std::vector<int64_t> rule_keys(const std::string& task, const Episode& ep, const std::vector<std::string>& phases,
                               const std::string& where) {
  auto ev = [&](const std::string& e) { return resolve_key_event(ep, phases, e, where); };
  const int64_t T = ep.length();
  if (task == "PickCube") return {ev("first:is_grasped"), T};
  if (task == "StackCube") return {ev("first:is_cubeA_grasped"), a_on_b_before_release(ep, phases, where), T};
  if (task == "PegInsertionSide") return {ev("first:is_grasped"), ev("first:pre_inserted"), T};
  if (task == "TurnFaucet") return {ev("first:is_contacted"), T};
  fail(where, "env_info.env_id", "no manual key-state rules for task '" + task +
                                     "' (PickCube, StackCube, PegInsertionSide, TurnFaucet)");
}

}  // namespace

Keys baseline_manual_rules(const GroundingInput& in, const BaselineOptions&) {
  Keys keys = empty_keys(in, "manual-rules", {{"rules", in.task}});
  for (int64_t i = 0; i < in.N(); ++i) {
    auto r = rule_keys(in.task, in.episodes[i], in.phase_names, in.demos_path);
    // Rules may coincide or (StackCube's fallback) cross; keep them ordered.
    std::sort(r.begin(), r.end());
    const auto idx = assign_in_order(r, in.K(), in.episodes[i].length());
    for (int k = 0; k < in.K(); ++k) keys.trajectories[i].keys[k] = {idx[k], 1.0};
  }
  return keys;
}

}  // namespace ig
