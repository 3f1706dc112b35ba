#pragma once
// What the report knows about the groundings it compares: each keys file
// with its grounding error, computed by exactly the code behind
// `ground-eval` (ground/evaluation/key_truth.h, ground/evaluation/grounding_metrics.h), and the
// ground truth they are measured against.
#include <cstdint>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "data/demo_file.h"
#include "ground/evaluation/grounding_metrics.h"
#include "ground/keys_file.h"

namespace ig::report {

struct MethodResult {
  std::string label;  // the keys file's method, made unique with the file's name if two share it
  std::string file;
  Keys keys;
  GroundingMetrics metrics;
};

struct GroundingResults {
  std::vector<std::vector<int64_t>> truth;  // [N][K] obs indices
  std::vector<MethodResult> methods;        // in --keys order
  int64_t N() const { return static_cast<int64_t>(truth.size()); }
};

// Reads every keys file and checks it against the demos and the spec (an
// empty list, or keys of other demos, is an ig::Error naming the file).
GroundingResults load_grounding(const std::vector<std::string>& keys_files, const DemoReader& demos,
                                const ConceptSpec& spec, const std::string& spec_path);

// The trajectories shown by default: those with the smallest, the median
// and the largest mean |error| of the first method (distinct, file order).
std::vector<int64_t> default_trajectories(const GroundingResults& g, int count = 3);

// Mean |pred - truth| over the K concepts of trajectory i for method m.
double trajectory_error(const GroundingResults& g, size_t m, int64_t i);

}  // namespace ig::report
