#pragma once
// The enhanced compatibility of Eq. 2 (docs/method.md §2):
//   f^c[i,k,t] = (1/M) sum_m softmax_t(tau * f[i,k,m,:])[t]
// with the softmax over each trajectory's own valid frames t < lengths[i].
// Plain C++ (no torch): it is an input to KSL-Net and to the baselines.
#include <cstdint>
#include <vector>

#include "data/array.h"
#include "vlm/scores_file.h"

namespace ig {

// One (i,k): `f` holds M rows of `stride` floats; the first `T` of each row
// are valid. Returns T values summing to 1. Numerically stable (max
// subtracted before exp).
std::vector<float> enhanced_compatibility(const float* f, int64_t M, int64_t stride, int64_t T, double tau);

// All of them: [N, K, Tmax]; padding entries (t >= lengths[i]) are 0.
Array<float> enhanced_compatibility(const Scores& s, double tau);
// With the file's own logit scale.
inline Array<float> enhanced_compatibility(const Scores& s) { return enhanced_compatibility(s, s.logit_scale); }

}  // namespace ig
