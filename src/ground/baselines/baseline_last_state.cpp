// Last state: every concept's key state is the final observation T -- the
// goal, which is what a policy conditioned on the goal alone would use.
#include "ground/baselines/baselines.h"

namespace ig {

Keys baseline_last_state(const GroundingInput& in, const BaselineOptions&) {
  Keys keys = empty_keys(in, "last-state", nlohmann::json::object());
  for (auto& tr : keys.trajectories)
    for (auto& k : tr.keys) k = {tr.length, 1.0};
  return keys;
}

}  // namespace ig
