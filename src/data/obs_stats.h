#pragma once
// Per-dimension statistics of the flat observations of a demo set: the scale
// on which baselines and the synthetic VLM compare states. One pass over
// every frame of every episode.
#include <vector>

#include "data/episode.h"

namespace ig {

struct ObsStats {
  std::vector<double> mean;
  // 1/std per dimension; 0 for a constant dimension (it carries no
  // information, and standardising it gives exactly 0).
  std::vector<double> inv_std;
};

// Needs at least one episode; all must share obs.dim(1).
ObsStats obs_stats(const std::vector<Episode>& episodes);

}  // namespace ig
