#include "report/grounding_results.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "core/error.h"
#include "ground/evaluation/key_truth.h"

namespace ig::report {

GroundingResults load_grounding(const std::vector<std::string>& keys_files, const DemoReader& demos,
                                const ConceptSpec& spec, const std::string& spec_path) {
  if (keys_files.empty()) fail("--keys", "no keys files given: pass one or more keys.json from `infoground ground`");
  GroundingResults g;
  for (const auto& file : keys_files) {
    MethodResult m;
    m.file = file;
    m.keys = read_keys(file);
    if (m.keys.task != spec.task)
      fail(file, "task", "is '" + m.keys.task + "', the concept spec " + spec_path + " is for " + spec.task);
    KeyTruth truth = true_key_times(m.keys, file, demos, spec, spec_path);
    // The page shows every concept of every trajectory against its truth;
    // outside demos with concepts or episodes that have none are measured
    // by `ground-eval`, which lists what it set aside.
    if (!truth.complete())
      fail(demos.path(), "episodes",
           "has concepts or episodes without ground truth (" + std::to_string(truth.unscored.size()) +
               " concepts unscored, " + std::to_string(truth.skipped.size()) +
               " episodes skipped); the report needs truth for all of them: use `infoground ground-eval`");
    if (g.truth.empty()) g.truth = std::move(truth.times);
    m.metrics = grounding_metrics(m.keys, g.truth, file);
    m.label = m.keys.method;
    g.methods.push_back(std::move(m));
  }
  // Same method twice (two seeds, two settings): tell them apart by file.
  for (auto& m : g.methods) {
    const auto same = std::count_if(g.methods.begin(), g.methods.end(),
                                    [&](const MethodResult& o) { return o.keys.method == m.keys.method; });
    if (same > 1) m.label = m.keys.method + " (" + std::filesystem::path(m.file).stem().string() + ")";
  }
  for (size_t a = 0; a < g.methods.size(); ++a)
    for (size_t b = a + 1; b < g.methods.size(); ++b)
      if (g.methods[a].label == g.methods[b].label) fail(g.methods[b].file, "", "given twice in --keys");
  return g;
}

double trajectory_error(const GroundingResults& g, size_t m, int64_t i) {
  const auto& keys = g.methods[m].keys.trajectories[i].keys;
  double sum = 0;
  for (size_t k = 0; k < keys.size(); ++k) sum += std::abs(double(keys[k].index - g.truth[i][k]));
  return sum / double(keys.size());
}

std::vector<int64_t> default_trajectories(const GroundingResults& g, int count) {
  std::vector<int64_t> order(g.N());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int64_t a, int64_t b) { return trajectory_error(g, 0, a) < trajectory_error(g, 0, b); });
  std::vector<int64_t> picks;
  for (int c = 0; c < count && !order.empty(); ++c) {
    const int64_t at = count == 1 ? 0 : int64_t(std::llround(double(c) * double(order.size() - 1) / (count - 1)));
    if (std::find(picks.begin(), picks.end(), order[at]) == picks.end()) picks.push_back(order[at]);
  }
  std::sort(picks.begin(), picks.end());
  return picks;
}

}  // namespace ig::report
