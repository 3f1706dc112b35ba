#pragma once
// From what `ground` loaded (demos + concept spec + validated scores,
// ground/baselines/baselines.h GroundingInput) to KSL-Net's tensors:
//   states      each episode's obs [T_i+1, S];
//   f^c         vlm/compatibility.h over each trajectory's own frames, with
//               the logit scale τ given (or the scores file's own);
//   image emb.  the scores file's image_embeddings [T_i+1, D], appended to
//               the per-step features when present;
//   e_k         the mean over the M paraphrases of the text embeddings when
//               the scores file has them, else a fixed one-hot of k.
// Then standardised and length-normalised by trajectory_features.
#include "ground/baselines/baselines.h"
#include "ground/trajectory_features.h"

namespace ig::ground {

// Per-trajectory arrays at their own lengths. Needs scores (ig::Error
// naming --scores otherwise).
RawGroundingInputs raw_grounding_inputs(const GroundingInput& in, double logit_scale);

// raw_grounding_inputs + build_trajectory_features. logit_scale < 0: the
// scores file's own.
// own_length: no length normalisation (trajectory_features.h).
TrajectoryFeatures grounding_features(const GroundingInput& in, double logit_scale, LengthStrategy length,
                                      bool own_length = false);

}  // namespace ig::ground
