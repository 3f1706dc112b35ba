// f^c (Eq. 2) against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "vlm/compatibility.h"

TEST(Compatibility, HandComputedTwoParaphrases) {
  // tau * f1 = [0, ln 2, ln 3] -> softmax [1,2,3]/6; f2 constant -> 1/3 each.
  const double tau = 2.0;
  const float f[2][3] = {{0.f, float(std::log(2.0) / tau), float(std::log(3.0) / tau)}, {0.25f, 0.25f, 0.25f}};
  const auto fc = ig::enhanced_compatibility(&f[0][0], 2, 3, 3, tau);
  ASSERT_EQ(fc.size(), 3u);
  EXPECT_NEAR(fc[0], (1.0 / 6 + 1.0 / 3) / 2, 1e-6);
  EXPECT_NEAR(fc[1], (2.0 / 6 + 1.0 / 3) / 2, 1e-6);
  EXPECT_NEAR(fc[2], (3.0 / 6 + 1.0 / 3) / 2, 1e-6);
}

TEST(Compatibility, LogitScaleSharpens) {
  const float f[4] = {0.20f, 0.30f, 0.25f, 0.20f};
  const auto soft = ig::enhanced_compatibility(f, 1, 4, 4, 1.0);
  const auto sharp = ig::enhanced_compatibility(f, 1, 4, 4, 100.0);
  // tau = 100: exp(10) vs exp(5) vs 1: the peak takes e^10/(e^10+e^5+2).
  EXPECT_NEAR(sharp[1], std::exp(10.0) / (std::exp(10.0) + std::exp(5.0) + 2), 1e-5);
  EXPECT_LT(soft[1], 0.27);
  EXPECT_GT(sharp[1], 0.99);
}

TEST(Compatibility, SoftmaxOverEachTrajectorysOwnLength) {
  ig::Scores s;
  s.scores = ig::Array<float>({2, 1, 1, 4}, 0.f);
  s.lengths = {4, 2};
  // trajectory 1 has two valid frames; the padding (huge) must not count.
  float* r1 = s.series(1, 0, 0);
  r1[0] = 0.f, r1[1] = float(std::log(3.0)), r1[2] = 1000.f, r1[3] = 1000.f;
  const auto fc = ig::enhanced_compatibility(s, 1.0);
  ASSERT_EQ(fc.shape, (std::vector<int64_t>{2, 1, 4}));
  for (int t = 0; t < 4; ++t) EXPECT_NEAR(fc.data[t], 0.25, 1e-6);  // constant row: uniform
  EXPECT_NEAR(fc.data[4], 0.25, 1e-6);
  EXPECT_NEAR(fc.data[5], 0.75, 1e-6);
  EXPECT_EQ(fc.data[6], 0.f);
  EXPECT_EQ(fc.data[7], 0.f);
}

TEST(Compatibility, NoOverflowAtLargeScores) {
  const float f[3] = {1000.f, 1001.f, 999.f};
  const auto fc = ig::enhanced_compatibility(f, 1, 3, 3, 100.0);
  double sum = 0;
  for (float v : fc) {
    EXPECT_TRUE(std::isfinite(v));
    sum += v;
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_NEAR(fc[1], 1.0, 1e-6);
}
