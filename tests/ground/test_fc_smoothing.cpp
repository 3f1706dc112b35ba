// Annealed f^c smoothing (ground/ksl/fc_smoothing.h) against hand-computed
// values: a normalised Gaussian convolution that leaves padding at 0 and
// rows at mean 1, and a linear σ schedule.
#include <gtest/gtest.h>

#include "ground/ksl/fc_smoothing.h"

using namespace ig::ground;

TEST(FcSmoothing, NormalisedGaussianConvolutionAtMeanOne) {
  // f = [0, 3, 0], σ = 1: w(0) = 1, w(1) = e^-1/2, w(2) = e^-2.
  // s0 = 3 w1 / (1 + w1 + w2), s1 = 3 / (1 + 2 w1), s2 = s0; then / mean.
  auto fc = torch::tensor({0.f, 3.f, 0.f}).view({1, 1, 3});
  auto out = smooth_over_time(fc, torch::ones({1, 3}), 1.0);
  EXPECT_NEAR(out[0][0][0].item<float>(), 0.909730f, 1e-5);
  EXPECT_NEAR(out[0][0][1].item<float>(), 1.180541f, 1e-5);
  EXPECT_NEAR(out[0][0][2].item<float>(), 0.909730f, 1e-5);
}

TEST(FcSmoothing, PaddingStaysZeroAndIsLeftOut) {
  // Trajectory of 2 valid frames [0, 3] padded with a junk 7: the junk is
  // ignored. s0 = 3 w1 / (1 + w1), s1 = 3 / (1 + w1); mean over 2 frames.
  auto fc = torch::tensor({0.f, 3.f, 7.f}).view({1, 1, 3});
  auto valid = torch::tensor({1.f, 1.f, 0.f}).view({1, 3});
  auto out = smooth_over_time(fc, valid, 1.0);
  EXPECT_NEAR(out[0][0][0].item<float>(), 0.755081f, 1e-5);
  EXPECT_NEAR(out[0][0][1].item<float>(), 1.244919f, 1e-5);
  EXPECT_EQ(out[0][0][2].item<float>(), 0.f);
}

TEST(FcSmoothing, WideKernelFlattensAndZeroKeeps) {
  auto fc = torch::rand({2, 3, 9}) * 5;
  EXPECT_TRUE(torch::equal(smooth_over_time(fc, torch::ones({2, 9}), 0.0), fc));
  auto flat = smooth_over_time(fc, torch::ones({2, 9}), 1e4);
  EXPECT_TRUE(torch::allclose(flat, torch::ones_like(flat), 1e-4, 1e-4));
}

TEST(FcSmoothing, LinearAnnealToZero) {
  EXPECT_DOUBLE_EQ(annealed_sigma(8.0, 0, 4), 8.0);
  EXPECT_DOUBLE_EQ(annealed_sigma(8.0, 1, 4), 6.0);
  EXPECT_DOUBLE_EQ(annealed_sigma(8.0, 3, 4), 2.0);
  EXPECT_DOUBLE_EQ(annealed_sigma(8.0, 4, 4), 0.0);
  EXPECT_DOUBLE_EQ(annealed_sigma(8.0, 0, 0), 0.0);
}
