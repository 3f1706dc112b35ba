#include "ground/evaluation/key_truth.h"

#include "core/error.h"
#include "data/key_events.h"
#include "ground/keys_for_demos.h"

namespace ig {

namespace {

// The event each concept is measured by (empty: unscored, with the reason).
std::vector<std::string> events_for(const ConceptSpec& spec, bool outside, const Episode& first,
                                    const std::string& demos, std::vector<UnscoredConcept>& unscored) {
  std::vector<std::string> events;
  for (int k = 0; k < spec.K(); ++k) {
    const Concept& c = spec.concepts[k];
    std::string ev = c.event;
    if (outside) {
      if (c.outside_event_set) {
        ev = c.outside_event;
        if (ev.empty()) unscored.push_back({k, "the spec says no event applies to outside demos (outside_event: null)"});
      } else if (ev.rfind("enter:", 0) == 0) {
        unscored.push_back({k, "its event '" + ev + "' needs expert phases, which outside demos do not have (no outside_event)"});
        ev.clear();
      } else if (ev.empty()) {
        unscored.push_back({k, "no event"});
      }
      const auto colon = ev.find(':');
      if (!ev.empty() && colon != std::string::npos && !first.flags.count(ev.substr(colon + 1))) {
        unscored.push_back({k, "its event '" + ev + "' needs flag '" + ev.substr(colon + 1) + "', which " + demos +
                                   " does not store (`infoground demos render` derives flags from states)"});
        ev.clear();
      }
    }
    events.push_back(ev);
  }
  return events;
}

}  // namespace

Keys KeyTruth::restrict(const Keys& keys) const {
  Keys sub = keys;
  sub.concept_names.clear();
  for (int k : scored) sub.concept_names.push_back(keys.concept_names[k]);
  sub.trajectories.clear();
  for (int64_t i : episodes) {
    TrajectoryKeys t = keys.trajectories[i];
    t.keys.clear();
    for (int k : scored) t.keys.push_back(keys.trajectories[i].keys[k]);
    sub.trajectories.push_back(t);
  }
  return sub;
}

KeyTruth true_key_times(const Keys& keys, const std::string& keys_path, const DemoReader& demos,
                        const ConceptSpec& spec, const std::string& spec_path) {
  if (spec.K() != keys.K())
    fail(keys_path, "concept_names",
         "has K = " + std::to_string(keys.K()) + " concepts, the spec " + spec_path + " has " + std::to_string(spec.K()));
  if (spec.task != demos.task())
    fail(spec_path, "task", "is '" + spec.task + "', the demo file " + demos.path() + " is " + demos.task());
  check_keys_for_demos(keys, keys_path, demos);
  KeyTruth truth;
  const auto phases = expert_phase_names(demos.env_info(), demos.path());
  truth.outside = phases.empty();
  const std::vector<std::string> events = events_for(spec, truth.outside, demos.read(0), demos.path(), truth.unscored);
  for (int k = 0; k < spec.K(); ++k)
    if (!events[k].empty() || !truth.outside) {
      truth.scored.push_back(k);
      truth.events.push_back(events[k]);
    }
  if (truth.scored.empty()) {
    std::string why;
    for (const auto& u : truth.unscored) why += (why.empty() ? "" : "; ") + ("concept " + std::to_string(u.k) + ": " + u.reason);
    fail(spec_path, "concepts", "no concept can be scored on the outside demos " + demos.path() + " (" + why + ")");
  }
  for (int64_t i = 0; i < demos.size(); ++i) {
    const Episode ep = demos.read(i);
    try {
      truth.times.push_back(key_event_times(ep, phases, truth.events, demos.path()));
      truth.episodes.push_back(i);
    } catch (const Error& e) {
      if (!truth.outside) throw;
      truth.skipped.push_back({ep.episode_id, e.what()});
    }
  }
  if (truth.times.empty())
    fail(demos.path(), "episodes", "no episode has every scored concept's event: " + truth.skipped[0].reason);
  return truth;
}

}  // namespace ig
