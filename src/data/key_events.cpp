#include "data/key_events.h"

#include <algorithm>

#include "core/error.h"

namespace ig {

namespace {

struct ParsedEvent {
  enum Kind { kEnter, kFirst, kLast, kFinal } kind;
  std::string name;  // phase or flag; empty for final
};

ParsedEvent parse_event(const std::string& event, const std::string& where, const std::string& field) {
  if (event == "final") return {ParsedEvent::kFinal, ""};
  const auto colon = event.find(':');
  if (colon == std::string::npos || colon + 1 >= event.size())
    fail(where, field,
         "event '" + event + "' is not one of enter:<phase>, first:<flag>, last:<flag>, final (docs/formats.md)");
  const std::string kind = event.substr(0, colon), name = event.substr(colon + 1);
  if (kind == "enter") return {ParsedEvent::kEnter, name};
  if (kind == "first") return {ParsedEvent::kFirst, name};
  if (kind == "last") return {ParsedEvent::kLast, name};
  fail(where, field, "event '" + event + "' has unknown kind '" + kind + "' (expected enter, first, last or final)");
}

}  // namespace

std::vector<std::string> expert_phase_names(const nlohmann::json& env_info, const std::string& where) {
  std::vector<std::string> names;
  if (!env_info.is_object() || !env_info.contains("expert_phases")) return names;
  const auto& p = env_info.at("expert_phases");
  if (!p.is_array()) fail(where, "env_info.expert_phases", "expected an array of phase names");
  for (size_t i = 0; i < p.size(); ++i) {
    if (!p[i].is_string()) fail(where, "env_info.expert_phases[" + std::to_string(i) + "]", "expected a string");
    names.push_back(p[i].get<std::string>());
  }
  return names;
}

void check_event_syntax(const std::string& event, const std::string& where, const std::string& field) {
  parse_event(event, where, field);
}

int64_t resolve_key_event(const Episode& ep, const std::vector<std::string>& phase_names, const std::string& event,
                          const std::string& where) {
  const std::string field = "episode " + std::to_string(ep.episode_id);
  const ParsedEvent e = parse_event(event, where, field);
  const int64_t T = ep.length();
  switch (e.kind) {
    case ParsedEvent::kFinal:
      return T;
    case ParsedEvent::kEnter: {
      const auto it = std::find(phase_names.begin(), phase_names.end(), e.name);
      if (it == phase_names.end()) {
        std::string known;
        for (const auto& n : phase_names) known += (known.empty() ? "" : ", ") + n;
        fail(where, "env_info.expert_phases",
             "event '" + event + "': no phase '" + e.name + "'" +
                 (phase_names.empty() ? " (the file lists no expert phases)" : " (phases: " + known + ")"));
      }
      if (ep.phase.empty())
        fail(where, field + ": infos/phase", "event '" + event + "' needs expert phases, the episode has none");
      const int32_t idx = static_cast<int32_t>(it - phase_names.begin());
      // phase[t] describes obs[t] (t < T); the final obs T continues the last phase.
      for (int64_t t = 0; t < static_cast<int64_t>(ep.phase.size()); ++t)
        if (ep.phase[t] >= idx) return t;
      fail(where, field + ": infos/phase", "event '" + event + "': the expert never reached phase '" + e.name + "'");
    }
    case ParsedEvent::kFirst:
    case ParsedEvent::kLast: {
      const auto f = ep.flags.find(e.name);
      if (f == ep.flags.end()) {
        std::string known;
        for (const auto& [n, _] : ep.flags) known += (known.empty() ? "" : ", ") + n;
        fail(where, field + ": infos/" + e.name,
             "event '" + event + "': no such flag" + (known.empty() ? "" : " (flags: " + known + ")"));
      }
      const auto& v = f->second;
      if (e.kind == ParsedEvent::kFirst) {
        for (int64_t t = 0; t < static_cast<int64_t>(v.size()); ++t)
          if (v[t]) return t + 1;
      } else {
        for (int64_t t = static_cast<int64_t>(v.size()) - 1; t >= 0; --t)
          if (v[t]) return t + 1;
      }
      fail(where, field + ": infos/" + e.name, "event '" + event + "': the flag is never true");
    }
  }
  fail(where, field, "unreachable event kind");
}

std::vector<int64_t> key_event_times(const Episode& ep, const std::vector<std::string>& phase_names,
                                     const std::vector<std::string>& events, const std::string& where) {
  std::vector<int64_t> out;
  out.reserve(events.size());
  for (size_t k = 0; k < events.size(); ++k) {
    if (events[k].empty())
      fail(where, "concepts[" + std::to_string(k) + "].event",
           "has no ground-truth event, so there is no true key time to measure against");
    out.push_back(resolve_key_event(ep, phase_names, events[k], where));
  }
  return out;
}

}  // namespace ig
