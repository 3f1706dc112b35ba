// VLM-only: each concept's key state is the frame the VLM likes best,
// argmax_t f^c[i,k,t] (ties: the earliest). Probability: f^c there.
#include <algorithm>

#include "ground/baselines/baselines.h"
#include "vlm/compatibility.h"

namespace ig {

Keys baseline_vlm_only(const GroundingInput& in, const BaselineOptions& opt) {
  const Scores& s = require_scores(in, "vlm-only");
  const double tau = opt.logit_scale < 0 ? s.logit_scale : opt.logit_scale;
  Keys keys = empty_keys(in, "vlm-only", {{"logit_scale", tau}});
  const Array<float> fc = enhanced_compatibility(s, tau);
  const int64_t K = s.K(), Tmax = s.Tmax();
  for (int64_t i = 0; i < in.N(); ++i)
    for (int64_t k = 0; k < K; ++k) {
      const float* row = fc.data.data() + (i * K + k) * Tmax;
      int64_t best = 0;
      for (int64_t t = 1; t < s.lengths[i]; ++t)
        if (row[t] > row[best]) best = t;
      keys.trajectories[i].keys[k] = {best, row[best]};
    }
  return keys;
}

}  // namespace ig
