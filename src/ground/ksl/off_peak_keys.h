#pragma once
// A check on a KSL-Net result: the compatibility term −f^c(t̂) only has a
// gradient where f^c has a slope near t̂, so a concept whose keys started
// far from its f^c peak can stay there (docs/ksl-net.md, "Stuck concepts").
// Such keys sit where f^c is nearly zero. On the simulated demos a stuck
// concept had 93-94 % of its keys there, a healthy one at most 29 %.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace ig::ground {

// Share of trajectories, per concept, whose key (normalised index) sits
// where f^c is below `fraction` of that trajectory's largest f^c for the
// concept. fc [N, K, T]; index N rows of K.
std::vector<double> off_peak_share(const torch::Tensor& fc, const std::vector<std::vector<int64_t>>& index,
                                   double fraction = 0.1);

// The share above which ground_ksl warns that a concept is stuck.
constexpr double kStuckShare = 0.5;

}  // namespace ig::ground
