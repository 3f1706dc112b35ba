#pragma once
// The report's charts as Vega-Lite specifications (JSON, data inlined);
// the page hands them to vega-embed. Each function builds one chart.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "eval/policy_results.h"
#include "report/grounding_results.h"
#include "vlm/scores_file.h"

namespace ig::report {

// "1. Robotic arm positioned above the cube." -- facet and axis labels.
std::vector<std::string> concept_labels(const ConceptSpec& spec);
// Label of trajectory i in charts and montages: "episode <id> (#i)".
std::string trajectory_label(const Keys& keys, int64_t i);
// Method colours: ground truth in black, then the methods in --keys order.
nlohmann::json method_color_scale(const GroundingResults& g);
extern const char* const kTruthLabel;  // "ground truth"

// Histogram of pred - true per concept (one panel each), methods overlaid.
nlohmann::json error_histogram_chart(const GroundingResults& g, const ConceptSpec& spec);

// f^c over time for the chosen trajectories (rows) and concepts (columns),
// the band of the M paraphrases' own softmax curves around it (their min
// and max), and a rule at each method's key and at the true key.
nlohmann::json key_curves_chart(const GroundingResults& g, const ConceptSpec& spec, const Scores& scores,
                                const std::vector<int64_t>& trajectories);

// Per concept, each paraphrase's own argmax grounding error (mean |argmax_t
// softmax(tau f[i,k,m,:]) - truth| over all trajectories): how much the
// wording alone moves the key.
nlohmann::json paraphrase_spread_chart(const GroundingResults& g, const ConceptSpec& spec, const Scores& scores);

// Success % against model.step, one panel per task / split, one line per
// method (eval::method_label: "BC", "DT", "CoTPC (<keys>)"): at each step
// the mean over the results there (the train seeds' runs), each run's own
// point shown faintly. Every evaluated checkpoint counts, not only a run's
// newest as in the success tables. split_keys: a line per keys file, as
// `policy table --split-keys` gives a row per keys file.
nlohmann::json learning_curves_chart(const std::vector<eval::PolicyResults>& results, bool split_keys = false);

// The learning curves' lines: (task / split, method, step) -> mean success %
// and the number of results averaged, in first-seen panel and method order.
struct CurvePoint {
  std::string panel, method;
  int64_t step = 0;
  double success = 0;  // %, 0..100
  int n = 0;
};
std::vector<CurvePoint> learning_curve_points(const std::vector<eval::PolicyResults>& results, bool split_keys = false);

}  // namespace ig::report
