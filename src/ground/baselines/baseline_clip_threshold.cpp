// CLIP-threshold (InfoCon's baseline): the first frame whose f^c reaches
// the midpoint (max + min) / 2 of that trajectory's f^c curve. A VLM that
// rises early and plateaus answers early; one with a sharp peak answers at
// the peak's rising edge. Probability: f^c there.
#include <algorithm>

#include "ground/baselines/baselines.h"
#include "vlm/compatibility.h"

namespace ig {

Keys baseline_clip_threshold(const GroundingInput& in, const BaselineOptions& opt) {
  const Scores& s = require_scores(in, "clip-threshold");
  const double tau = opt.logit_scale < 0 ? s.logit_scale : opt.logit_scale;
  Keys keys = empty_keys(in, "clip-threshold", {{"logit_scale", tau}});
  const Array<float> fc = enhanced_compatibility(s, tau);
  const int64_t K = s.K(), Tmax = s.Tmax();
  for (int64_t i = 0; i < in.N(); ++i)
    for (int64_t k = 0; k < K; ++k) {
      const float* row = fc.data.data() + (i * K + k) * Tmax;
      const int64_t L = s.lengths[i];
      float lo = row[0], hi = row[0];
      for (int64_t t = 1; t < L; ++t) lo = std::min(lo, row[t]), hi = std::max(hi, row[t]);
      const float thr = 0.5f * (lo + hi);
      int64_t at = 0;
      while (at < L - 1 && row[at] < thr) ++at;
      keys.trajectories[i].keys[k] = {at, row[at]};
    }
  return keys;
}

}  // namespace ig
