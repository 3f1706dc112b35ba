#include "ground/evaluation/grounding_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"

namespace ig {

namespace {

// Sums that become the means of one ConceptMetrics.
struct Acc {
  double abs = 0, pct = 0, signed_ = 0, bias = 0;
  int64_t n = 0, w2 = 0, w5 = 0, none = 0, viol = 0;
  void add(int64_t pred, int64_t truth, int64_t T, int64_t bias_offset, bool bias_missing) {
    const int64_t e = pred - truth;
    const int64_t a = e < 0 ? -e : e;
    abs += a;
    pct += 100.0 * a / static_cast<double>(T);
    signed_ += e;
    w2 += a <= 2;
    w5 += a <= 5;
    bias += bias_offset;
    none += bias_missing;
    ++n;
  }
  ConceptMetrics done(const std::string& name) const {
    ConceptMetrics m;
    m.name = name;
    m.n = n;
    const double d = n ? static_cast<double>(n) : 1.0;
    m.mae_frames = abs / d;
    m.mae_percent = pct / d;
    m.mean_signed = signed_ / d;
    m.within2 = w2 / d;
    m.within5 = w5 / d;
    m.avg_bias = bias / d;
    m.bias_none = none;
    m.order_violations = viol;
    return m;
  }
};

}  // namespace

GroundingMetrics grounding_metrics(const Keys& keys, const std::vector<std::vector<int64_t>>& truth,
                                   const std::string& where) {
  const int K = keys.K();
  if (static_cast<int64_t>(truth.size()) != keys.N())
    fail(where, "trajectories",
         "the keys file has " + std::to_string(keys.N()) + " trajectories, the demos " +
             std::to_string(truth.size()));
  std::vector<Acc> per(K);
  Acc all;
  int64_t bad_traj = 0;
  for (int64_t i = 0; i < keys.N(); ++i) {
    const auto& tr = keys.trajectories[i];
    if (static_cast<int>(truth[i].size()) != K || static_cast<int>(tr.keys.size()) != K)
      fail(where, "trajectories[" + std::to_string(i) + "].keys",
           "expected K = " + std::to_string(K) + " keys (the spec has " + std::to_string(truth[i].size()) + ")");
    const int64_t T = tr.length;
    for (int k = 0; k < K; ++k) {
      const int64_t t_true = truth[i][k];
      // Nearest predicted key (any concept) at or after the true one.
      int64_t best = std::numeric_limits<int64_t>::max();
      for (const auto& p : tr.keys)
        if (p.index >= t_true) best = std::min(best, p.index - t_true);
      const bool missing = best == std::numeric_limits<int64_t>::max();
      const int64_t offset = missing ? T - t_true : best;
      per[k].add(tr.keys[k].index, t_true, T, offset, missing);
      all.add(tr.keys[k].index, t_true, T, offset, missing);
    }
    bool bad = false;
    for (int k = 0; k + 1 < K; ++k)
      if (tr.keys[k].index > tr.keys[k + 1].index) {
        ++per[k].viol;
        ++all.viol;
        bad = true;
      }
    bad_traj += bad;
  }
  GroundingMetrics m;
  for (int k = 0; k < K; ++k) m.per_concept.push_back(per[k].done(keys.concept_names[k]));
  m.overall = all.done("overall");
  m.trajectories_with_violation = bad_traj;
  return m;
}

std::string metrics_table(const GroundingMetrics& m) {
  std::string out =
      "| concept | n | MAE (frames) | MAE (% of T) | within ±2 | within ±5 | mean signed | avg bias | "
      "order viol. |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  char buf[512];
  auto row = [&](const ConceptMetrics& c, const std::string& label) {
    std::snprintf(buf, sizeof buf, "| %s | %lld | %.2f | %.2f | %.1f%% | %.1f%% | %+.2f | %.2f%s | %lld |\n",
                  label.c_str(), static_cast<long long>(c.n), c.mae_frames, c.mae_percent, 100 * c.within2,
                  100 * c.within5, c.mean_signed, c.avg_bias,
                  c.bias_none ? (" (" + std::to_string(c.bias_none) + " none)").c_str() : "",
                  static_cast<long long>(c.order_violations));
    out += buf;
  };
  for (size_t k = 0; k < m.per_concept.size(); ++k)
    row(m.per_concept[k], std::to_string(k + 1) + ". " + m.per_concept[k].name);
  row(m.overall, "**overall**");
  out += "\ntrajectories with an order violation: " + std::to_string(m.trajectories_with_violation) + "\n";
  return out;
}

static nlohmann::json concept_json(const ConceptMetrics& c) {
  return {{"name", c.name},          {"n", c.n},
          {"mae_frames", c.mae_frames}, {"mae_percent", c.mae_percent},
          {"within2", c.within2},    {"within5", c.within5},
          {"mean_signed", c.mean_signed}, {"avg_bias", c.avg_bias},
          {"bias_none", c.bias_none}, {"order_violations", c.order_violations}};
}

nlohmann::json to_json(const GroundingMetrics& m) {
  nlohmann::json per = nlohmann::json::array();
  for (const auto& c : m.per_concept) per.push_back(concept_json(c));
  return {{"version", 1},
          {"per_concept", per},
          {"overall", concept_json(m.overall)},
          {"trajectories_with_violation", m.trajectories_with_violation}};
}

}  // namespace ig
