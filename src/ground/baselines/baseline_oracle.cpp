// Oracle: the ground-truth key states, i.e. the concept spec's events
// resolved on each episode (data/key_events.h) -- the same times
// `ground-eval` compares against. Not a grounding method: the upper bound a
// policy trained on perfect keys shows, which none of the methods can.
#include "core/error.h"
#include "data/key_events.h"
#include "ground/baselines/baselines.h"

namespace ig {

Keys baseline_oracle(const GroundingInput& in, const BaselineOptions&) {
  std::vector<std::string> events;
  for (const auto& c : in.spec.concepts) events.push_back(c.event);
  Keys keys = empty_keys(in, "oracle", {{"events", events}});
  for (int64_t i = 0; i < in.N(); ++i) {
    const auto t = key_event_times(in.episodes[i], in.phase_names, events, in.demos_path);
    for (int k = 0; k < in.K(); ++k) keys.trajectories[i].keys[k] = {t[k], 1.0};
  }
  return keys;
}

}  // namespace ig
