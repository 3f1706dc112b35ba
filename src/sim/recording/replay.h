#pragma once
// Replaying a stored episode: reset the task with the episode's seed, restore
// env_states[0] exactly (Env::set_state), apply the stored actions and
// compare what the simulator observes with what the file stored. Used by
// `demos replay` and by later stages to re-render frames that were not
// stored (so demo files need not carry them).
#include <cstdint>

#include "data/episode.h"
#include "sim/world/env.h"

namespace ig::sim {

struct ReplayResult {
  // The stored episode with obs and env_states as replayed (and frames
  // rendered when asked); everything else copied from the input.
  Episode episode;
  double max_obs_deviation = 0;    // max |obs_replayed - obs_stored| over all rows and dims
  int64_t worst_row = 0;           // obs row where it occurs
  double max_state_deviation = 0;  // the same for env_states
};

// `env` must be of the episode's task with matching obs/state sizes
// (ig::Error otherwise). render != nullptr: also renders T+1 frames.
ReplayResult replay_episode(Env& env, const Episode& episode, const RenderOptions* render = nullptr);

}  // namespace ig::sim
