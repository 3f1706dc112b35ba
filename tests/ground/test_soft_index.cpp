// Soft index and linear interpolation at continuous times, against
// hand-computed values, including the gradient w.r.t. the time.
#include <gtest/gtest.h>

#include "ground/ksl/soft_index.h"

using namespace ig::ground;

TEST(SoftIndex, ExpectedFrame) {
  auto p = torch::tensor({0.2f, 0.3f, 0.5f}).view({1, 1, 3});
  EXPECT_NEAR(soft_index(p).item<float>(), 1.3f, 1e-6);  // 0*.2 + 1*.3 + 2*.5
}

TEST(SoftIndex, SeriesInterpolationAndClamp) {
  auto series = torch::tensor({0.f, 10.f, 30.f, 60.f}).view({1, 1, 4}).expand({1, 3, 4}).contiguous();
  auto t = torch::tensor({1.5f, -1.f, 5.f}).view({1, 3});
  auto v = interpolate_series_at(series, t);
  EXPECT_NEAR(v[0][0].item<float>(), 20.f, 1e-5);
  EXPECT_NEAR(v[0][1].item<float>(), 0.f, 1e-5);   // clamped to frame 0
  EXPECT_NEAR(v[0][2].item<float>(), 60.f, 1e-5);  // clamped to frame T-1
}

TEST(SoftIndex, SeriesGradientIsLocalSlope) {
  auto series = torch::tensor({0.f, 10.f, 30.f, 60.f}).view({1, 1, 4});
  auto t = torch::tensor({2.25f}).view({1, 1}).requires_grad_(true);
  interpolate_series_at(series, t).sum().backward();
  EXPECT_NEAR(t.grad().item<float>(), 30.f, 1e-5);  // slope between frames 2 and 3
  // Exactly at the last frame the value is read from the last segment.
  auto t2 = torch::tensor({3.f}).view({1, 1}).requires_grad_(true);
  auto v2 = interpolate_series_at(series, t2);
  EXPECT_NEAR(v2.item<float>(), 60.f, 1e-5);
}

TEST(SoftIndex, StateInterpolation) {
  // values [1, 3, 2]: rows (0,1) (2,3) (4,7)
  auto values = torch::tensor({0.f, 1.f, 2.f, 3.f, 4.f, 7.f}).view({1, 3, 2});
  auto t = torch::tensor({0.5f, 1.75f}).view({1, 2});
  auto v = interpolate_at(values, t);  // [1, 2, 2]
  ASSERT_EQ(v.sizes(), (std::vector<int64_t>{1, 2, 2}));
  EXPECT_NEAR(v[0][0][0].item<float>(), 1.f, 1e-6);
  EXPECT_NEAR(v[0][0][1].item<float>(), 2.f, 1e-6);
  EXPECT_NEAR(v[0][1][0].item<float>(), 3.5f, 1e-6);
  EXPECT_NEAR(v[0][1][1].item<float>(), 6.f, 1e-6);
}

TEST(SoftIndex, SingleFrame) {
  auto values = torch::tensor({5.f}).view({1, 1, 1});
  auto v = interpolate_at(values, torch::tensor({0.7f}).view({1, 1}));
  EXPECT_NEAR(v.item<float>(), 5.f, 1e-6);
}
