#pragma once
// Trajectory length normalisation (method.md §2, paper A.4). KSL-Net needs
// every trajectory of a set at one length L. Three strategies:
//
//   interpolate  (default) linear resampling to L, by default the shortest
//                length in the set; row j samples the original at position
//                j·(n−1)/(L−1), so the first and last rows are kept exactly.
//   truncate     keep the first L rows (L = shortest length).
//   reflect-pad  append rows mirrored about the last row without repeating
//                it, like numpy.pad(mode="reflect") at the end only; pads
//                longer than the sequence keep bouncing between the ends
//                (L = longest length).
//
// "Length" here is a row count n (for observations of a T-action episode,
// n = T+1). Indices found at length L are mapped back to a trajectory's
// own rows with to_own_index, and forward with to_normalized_index.
#include <cstdint>
#include <string>
#include <vector>

#include "data/array.h"

namespace ig {

enum class LengthStrategy { Interpolate, Truncate, ReflectPad };

// "interpolate" | "truncate" | "reflect-pad"; anything else -> ig::Error
// naming `field`.
LengthStrategy parse_length_strategy(const std::string& name, const std::string& field = "length strategy");
std::string length_strategy_name(LengthStrategy s);

// The common length a strategy uses for a set: the shortest for
// interpolate and truncate, the longest for reflect-pad.
int64_t target_length(LengthStrategy s, const std::vector<int64_t>& lengths);

// [n, D] -> [L, D]. Preconditions (ig::Error otherwise): 2-D input with
// n >= 1, L >= 1; truncate needs L <= n, reflect-pad needs L >= n.
Array<float> resample_linear(const Array<float>& seq, int64_t L);
Array<float> truncate_rows(const Array<float>& seq, int64_t L);
Array<float> reflect_pad(const Array<float>& seq, int64_t L);
Array<float> normalize_length(const Array<float>& seq, int64_t L, LengthStrategy s);

// Every sequence of a set to one length (L = 0: target_length of the set).
std::vector<Array<float>> normalize_lengths(const std::vector<Array<float>>& seqs, LengthStrategy s, int64_t L = 0);

// Index maps between a trajectory's own rows [0, n) and normalised rows
// [0, L). Continuous, so soft indices map too.
//   interpolate: own = j·(n−1)/(L−1), its inverse forward.
//   truncate:    identity; forward clamps rows cut off (t >= L) to L−1.
//   reflect-pad: back folds a padded row onto the row it copies; forward
//                is the identity.
double to_own_index(double j, int64_t L, int64_t n, LengthStrategy s);
double to_normalized_index(double t, int64_t n, int64_t L, LengthStrategy s);
// to_own_index rounded to the nearest row, clamped to [0, n−1].
int64_t to_own_row(double j, int64_t L, int64_t n, LengthStrategy s);

}  // namespace ig
