#pragma once
// Keys at each trajectory's own resolution after an interpolated KSL-Net
// (issue 14, docs/ksl-net.md "Refinement in the cell"). With every demo
// resampled to the shortest length T, one normalised frame spans
// s_i = (L_i - 1) / (T - 1) of trajectory i's own frames, and the network
// cannot tell those frames apart: its key, mapped back, sits wherever the
// rounding puts it inside that span. The refinement lets the VLM decide
// there: the key moves to the frame of highest f^c (at own length) within
// ceil(s_i / 2) frames of it, never further, so a wrong f^c peak elsewhere
// in the trajectory cannot pull it away, and never past a neighbouring
// concept's key, so keys in the concepts' order stay in order.
#include <cstdint>
#include <vector>

#include "data/array.h"

namespace ig::ground {

// fc[i]: [K, L_i] f^c at trajectory i's own length; index[i][k]: the key
// at own length; T: the normalised length the network saw (T >= 2).
// Returns the refined keys. A key moves only to a strictly higher f^c
// (among equal maxima, the earliest), so a flat f^c leaves it where it is;
// concept k's window is also bounded below by concept k-1's refined key
// and above by concept k+1's unrefined one (where those lie on the right
// side of key k).
std::vector<std::vector<int64_t>> refine_keys_in_cell(const std::vector<Array<float>>& fc,
                                                      const std::vector<std::vector<int64_t>>& index, int64_t T);

// The half-width in own frames searched for a trajectory of L frames:
// ceil(((L - 1) / (T - 1)) / 2); 0 where L <= T (no frame is hidden).
int64_t refinement_half_width(int64_t L, int64_t T);

}  // namespace ig::ground
