#include "ground/grounding_inputs.h"

#include <cmath>

#include "core/error.h"
#include "vlm/compatibility.h"

namespace ig::ground {

RawGroundingInputs raw_grounding_inputs(const GroundingInput& in, double logit_scale) {
  if (!in.scores) fail("--scores", "KSL-Net needs VLM compatibility scores (infoground score)");
  const Scores& s = *in.scores;
  const double tau = logit_scale < 0 ? s.logit_scale : logit_scale;
  if (!(tau > 0) || !std::isfinite(tau)) fail("--logit-scale", "must be a positive number");
  const Array<float> fc = enhanced_compatibility(s, tau);  // [N, K, Tmax]
  const int64_t N = in.N(), K = s.K(), Tmax = s.Tmax();
  RawGroundingInputs raw;
  for (int64_t i = 0; i < N; ++i) {
    const Episode& ep = in.episodes[i];
    const int64_t L = ep.obs.dim(0);
    raw.obs.push_back(ep.obs);
    Array<float> f({K, L});
    for (int64_t k = 0; k < K; ++k)
      for (int64_t t = 0; t < L; ++t) f.at(k, t) = fc.data[(i * K + k) * Tmax + t];
    raw.fc.push_back(std::move(f));
    if (s.has_embeddings()) {
      const int64_t D = s.image_embeddings.dim(2);
      Array<float> e({L, D});
      const float* src = s.image_embeddings.data.data() + i * Tmax * D;
      std::copy(src, src + L * D, e.data.begin());
      raw.image_embeddings.push_back(std::move(e));
    }
  }
  if (!s.text_embeddings.empty()) {
    const int64_t M = s.text_embeddings.dim(1), D = s.text_embeddings.dim(2);
    raw.concept_embeddings = Array<float>({K, D});
    for (int64_t k = 0; k < K; ++k)
      for (int64_t m = 0; m < M; ++m)
        for (int64_t d = 0; d < D; ++d)
          raw.concept_embeddings.at(k, d) += s.text_embeddings.data[(k * M + m) * D + d] / static_cast<float>(M);
  }
  return raw;
}

TrajectoryFeatures grounding_features(const GroundingInput& in, double logit_scale, LengthStrategy length,
                                      bool own_length) {
  return build_trajectory_features(raw_grounding_inputs(in, logit_scale), length, in.scores_path, own_length);
}

}  // namespace ig::ground
