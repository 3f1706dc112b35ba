#pragma once
// Ground-truth key times: resolves a concept's `event` string
// (docs/formats.md, "Ground-truth events") against one recorded episode.
//
//   enter:<phase>  first obs index t with phase[t] >= index(<phase>)
//   first:<flag>   1 + the first t with infos/<flag>[t] true
//   last:<flag>    1 + the last t with infos/<flag>[t] true
//   final          T
//
// Results are observation indices in [0, T]. Anything that cannot be
// resolved (unknown phase or flag, an episode recorded without phases, a
// flag that is never true, a malformed event) is an ig::Error naming the
// file, the episode and the event -- never a silent default.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/episode.h"

namespace ig {

// Phase names in order, from a demo file's env_info.expert_phases; empty if
// the file has none (e.g. a ManiSkill2 recording). `where` names the file.
std::vector<std::string> expert_phase_names(const nlohmann::json& env_info, const std::string& where);

// Throws unless `event` is well formed (one of the four shapes above).
void check_event_syntax(const std::string& event, const std::string& where, const std::string& field);

// The obs index in [0, ep.length()] at which `event` happens in `ep`.
// `where` names the demo file in errors.
int64_t resolve_key_event(const Episode& ep, const std::vector<std::string>& phase_names, const std::string& event,
                          const std::string& where);

// All K ground-truth times of one episode, one per event (in concept
// order). Every event must be non-empty: a concept without `event` has no
// ground truth, reported naming concept k.
std::vector<int64_t> key_event_times(const Episode& ep, const std::vector<std::string>& phase_names,
                                     const std::vector<std::string>& events, const std::string& where);

}  // namespace ig
