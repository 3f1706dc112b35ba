// Grounding metrics against values computed by hand.
#include <gtest/gtest.h>

#include "core/error.h"
#include "ground/evaluation/grounding_metrics.h"

namespace {

ig::Keys two_trajectories() {
  ig::Keys k;
  k.method = "hand";
  k.concept_names = {"first", "second"};
  k.trajectories = {{0, 10, {{3, 1}, {8, 1}}}, {1, 20, {{12, 1}, {5, 1}}}};
  return k;
}

}  // namespace

TEST(GroundingMetrics, HandComputed) {
  // truth: trajectory 0 [2, 8] (T = 10), trajectory 1 [5, 15] (T = 20)
  const auto m = ig::grounding_metrics(two_trajectories(), {{2, 8}, {5, 15}}, "k.json");
  ASSERT_EQ(m.per_concept.size(), 2u);
  const auto& c0 = m.per_concept[0];
  EXPECT_EQ(c0.n, 2);
  EXPECT_DOUBLE_EQ(c0.mae_frames, 4.0);      // |3-2|, |12-5|
  EXPECT_DOUBLE_EQ(c0.mae_percent, 22.5);    // 10 %, 35 %
  EXPECT_DOUBLE_EQ(c0.within2, 0.5);
  EXPECT_DOUBLE_EQ(c0.within5, 0.5);
  EXPECT_DOUBLE_EQ(c0.mean_signed, 4.0);
  EXPECT_DOUBLE_EQ(c0.avg_bias, 0.5);        // 2 -> 3 (+1); 5 -> 5 (the other concept's key, 0)
  EXPECT_EQ(c0.bias_none, 0);
  EXPECT_EQ(c0.order_violations, 1);         // 12 > 5
  const auto& c1 = m.per_concept[1];
  EXPECT_DOUBLE_EQ(c1.mae_frames, 5.0);      // 0, 10
  EXPECT_DOUBLE_EQ(c1.mae_percent, 25.0);    // 0 %, 50 %
  EXPECT_DOUBLE_EQ(c1.within2, 0.5);
  EXPECT_DOUBLE_EQ(c1.mean_signed, -5.0);
  EXPECT_DOUBLE_EQ(c1.avg_bias, 2.5);        // 8 -> 8 (0); 15 -> none, T - 15 = 5
  EXPECT_EQ(c1.bias_none, 1);
  EXPECT_EQ(c1.order_violations, 0);
  EXPECT_DOUBLE_EQ(m.overall.mae_frames, 4.5);
  EXPECT_DOUBLE_EQ(m.overall.mae_percent, 23.75);
  EXPECT_DOUBLE_EQ(m.overall.within2, 0.5);
  EXPECT_DOUBLE_EQ(m.overall.within5, 0.5);
  EXPECT_DOUBLE_EQ(m.overall.mean_signed, -0.5);
  EXPECT_DOUBLE_EQ(m.overall.avg_bias, 1.5);
  EXPECT_EQ(m.overall.bias_none, 1);
  EXPECT_EQ(m.overall.order_violations, 1);
  EXPECT_EQ(m.trajectories_with_violation, 1);
}

TEST(GroundingMetrics, PerfectKeysAreZeroError) {
  const auto m = ig::grounding_metrics(two_trajectories(), {{3, 8}, {12, 5}}, "k.json");
  EXPECT_EQ(m.overall.mae_frames, 0);
  EXPECT_EQ(m.overall.within2, 1);
  EXPECT_EQ(m.overall.avg_bias, 0);
}

TEST(GroundingMetrics, TableAndJson) {
  const auto m = ig::grounding_metrics(two_trajectories(), {{2, 8}, {5, 15}}, "k.json");
  const std::string t = ig::metrics_table(m);
  EXPECT_NE(t.find("| 1. first | 2 | 4.00 | 22.50 | 50.0% | 50.0% | +4.00 | 0.50 | 1 |"), std::string::npos) << t;
  EXPECT_NE(t.find("2.50 (1 none)"), std::string::npos) << t;
  EXPECT_NE(t.find("**overall** | 4 | 4.50"), std::string::npos) << t;
  const auto j = ig::to_json(m);
  EXPECT_EQ(j["overall"]["mae_frames"], 4.5);
  EXPECT_EQ(j["per_concept"][1]["bias_none"], 1);
  EXPECT_EQ(j["trajectories_with_violation"], 1);
}

TEST(GroundingMetrics, ShapeMismatchIsAnError) {
  try {
    ig::grounding_metrics(two_trajectories(), {{2, 8}}, "k.json");
    FAIL();
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("k.json: trajectories"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ig::grounding_metrics(two_trajectories(), {{2, 8}, {5}}, "k.json"), ig::Error);
}
