#pragma once
// Grounding accuracy against ground truth (docs/method.md §3): per concept
// and overall, mean absolute error (frames and % of the trajectory's
// length T_i), share within ±2 and ±5 frames, order violations, and the
// "average bias".
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/keys_file.h"

namespace ig {

struct ConceptMetrics {
  std::string name;
  int64_t n = 0;              // trajectories
  double mae_frames = 0;      // mean |pred - true|
  double mae_percent = 0;     // mean 100 * |pred - true| / T_i
  double within2 = 0;         // share with |pred - true| <= 2
  double within5 = 0;         // share with |pred - true| <= 5
  double mean_signed = 0;     // mean (pred - true): early < 0 < late
  // Average bias: for the true key t*, the offset d = p - t* to the nearest
  // predicted key p (of any concept of that trajectory) with p >= t*. If no
  // predicted key is at or after t*, d = T_i - t* (the trajectory's end acts
  // as the key) and the case is counted in bias_none.
  double avg_bias = 0;
  int64_t bias_none = 0;
  // Trajectories with pred_k > pred_{k+1} (this concept and the next; 0 for
  // the last concept).
  int64_t order_violations = 0;
};

struct GroundingMetrics {
  std::vector<ConceptMetrics> per_concept;  // K
  ConceptMetrics overall;                   // over all (i,k) pairs; order_violations = sum of pairs
  int64_t trajectories_with_violation = 0;  // trajectories with any pred_k > pred_{k+1}
};

// truth[i][k]: ground-truth obs index. Keys and truth must agree in N and K
// (error otherwise, naming `where`).
GroundingMetrics grounding_metrics(const Keys& keys, const std::vector<std::vector<int64_t>>& truth,
                                   const std::string& where);

std::string metrics_table(const GroundingMetrics& m);  // markdown table
nlohmann::json to_json(const GroundingMetrics& m);

}  // namespace ig
