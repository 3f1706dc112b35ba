// Every KSL-Net loss against hand-computed values on small tensors.
#include <gtest/gtest.h>

#include <cmath>

#include "ground/losses/loss_compat.h"
#include "ground/losses/loss_entropy.h"
#include "ground/losses/loss_fit_fc.h"
#include "ground/losses/loss_infoboost.h"
#include "ground/losses/loss_order.h"

using namespace ig::ground;

TEST(LossCompat, InterpolatedAndPerTrajectory) {
  // traj 0 f^c = [1,2,3] read at 0.5 -> 1.5; traj 1 = [0,4,0] at 1 -> 4.
  auto fc = torch::tensor({1.f, 2.f, 3.f, 0.f, 4.f, 0.f}).view({2, 1, 3});
  auto t = torch::tensor({0.5f, 1.f}).view({2, 1});
  EXPECT_NEAR(loss_compat(fc, t).item<float>(), -(1.5f + 4.f) / 2.f, 1e-6);
}

TEST(LossCompat, SumsOverConcepts) {
  auto fc = torch::tensor({1.f, 2.f, 3.f, 6.f, 5.f, 4.f}).view({1, 2, 3});
  auto t = torch::tensor({2.f, 0.5f}).view({1, 2});
  EXPECT_NEAR(loss_compat(fc, t).item<float>(), -(3.f + 5.5f), 1e-6);
}

TEST(LossEntropy, NormalisedByLogTAndBatch) {
  // uniform over 4 frames: H = log 4 -> 1; half/half on two frames: log 2 -> 0.5.
  const float ninf = -std::numeric_limits<float>::infinity();
  auto lp = torch::tensor({std::log(0.25f), std::log(0.25f), std::log(0.25f), std::log(0.25f),  //
                           std::log(0.5f), std::log(0.5f), ninf, ninf})
                .view({2, 1, 4});
  auto v = loss_entropy(lp);
  EXPECT_TRUE(std::isfinite(v.item<float>()));
  EXPECT_NEAR(v.item<float>(), (1.f + 0.5f) / 2.f, 1e-6);
}

TEST(LossEntropy, IndicatorIsZero) {
  auto lp = torch::log_softmax(torch::tensor({0.f, 100.f, 0.f}).view({1, 1, 3}), -1);
  EXPECT_NEAR(loss_entropy(lp).item<float>(), 0.f, 1e-6);
}

TEST(LossOrder, HingeWithMargin) {
  // row 0: (1,5,4), n=2: max(1-5+2,0)=0, max(5-4+2,0)=3; row 1: (3,3,10): 2, 0.
  auto t = torch::tensor({1.f, 5.f, 4.f, 3.f, 3.f, 10.f}).view({2, 3});
  EXPECT_NEAR(loss_order(t, 2.0).item<float>(), (3.f + 2.f) / 2.f, 1e-6);
  EXPECT_NEAR(loss_order(torch::tensor({4.f}).view({1, 1}), 2.0).item<float>(), 0.f, 1e-6);
}

TEST(LossInfoboost, VarianceDifferenceAcrossBatch) {
  // dim 0: traj 0 = 0,1,2,3; traj 1 = 4,4,4,4. dim 1: all zero.
  auto s = torch::zeros({2, 4, 2});
  for (int t = 0; t < 4; ++t) {
    s[0][t][0] = static_cast<float>(t);
    s[1][t][0] = 4.f;
  }
  auto t_hat = torch::tensor({3.f, 3.f}).view({2, 1});
  // at t=2: {2,4} var 1; at t=1: {1,4} var 2.25; averaged over 2 dims.
  EXPECT_NEAR(loss_infoboost(s, t_hat, 1.0, 2.0).item<float>(), (1.f - 2.25f) / 2.f, 1e-6);
  // Interpolated: t_hat 2.5 -> times 1.5 ({1.5,4}: 1.5625) and 0.5 ({0.5,4}: 3.0625).
  auto t2 = torch::tensor({2.5f, 2.5f}).view({2, 1});
  EXPECT_NEAR(loss_infoboost(s, t2, 1.0, 2.0).item<float>(), (1.5625f - 3.0625f) / 2.f, 1e-6);
}

TEST(LossInfoboost, SumsOverConcepts) {
  auto s = torch::zeros({2, 4, 1});
  for (int t = 0; t < 4; ++t) s[0][t][0] = static_cast<float>(t);
  // concept 0 at 3 (as above, dim-mean over 1 dim): var(2 vs 0)=1, var(1 vs 0)=.25
  // concept 1 at 1: times 0 and -1 -> clamped 0: var 0 - var 0.
  auto t_hat = torch::tensor({3.f, 1.f, 3.f, 1.f}).view({2, 2});
  EXPECT_NEAR(loss_infoboost(s, t_hat, 1.0, 2.0).item<float>(), 1.f - 0.25f, 1e-6);
}

TEST(LossInfoboost, DifferenceEstimatorIsTheSpreadOfTheStepToTheKey) {
  // One dim. traj 0 = 0,1,2; traj 1 = 0,2,4; keys at 2, Δt 1, Δt' 2.
  // s(1) - s(2): {-1, -2}, var 0.25; s(0) - s(2): {-2, -4}, var 1.
  auto s = torch::tensor({0.f, 1.f, 2.f, 0.f, 2.f, 4.f}).view({2, 3, 1});
  auto t_hat = torch::tensor({2.f, 2.f}).view({2, 1});
  EXPECT_NEAR(loss_infoboost(s, t_hat, 1.0, 2.0, InfoEstimator::Difference).item<float>(), 0.25f - 1.f, 1e-6);
  // The marginal form on the same data: s(1) {1, 2} var 0.25; s(0) {0, 0} var 0.
  EXPECT_NEAR(loss_infoboost(s, t_hat, 1.0, 2.0, InfoEstimator::Marginal).item<float>(), 0.25f, 1e-6);
  // Interpolated: keys at 1.5 -> s(0.5) - s(1.5) = {-1, -2}: 0.25; s(0) - s(1.5)
  // clamped at 0: {-1.5, -3}: 0.5625.
  auto t2 = torch::tensor({1.5f, 1.5f}).view({2, 1});
  EXPECT_NEAR(loss_infoboost(s, t2, 1.0, 2.0, InfoEstimator::Difference).item<float>(), 0.25f - 0.5625f, 1e-6);
}

TEST(LossInfoboost, ConsensusIsTheSpreadAtTheKeysAndCannotShiftThemAll) {
  // One dim. traj 0 = 0,1,2,3; traj 1 = 0,2,4,6; keys at 1 and 2.
  // s(1) = 1, s(2) = 4: var 2.25 (Δt, Δt' unused).
  auto s = torch::tensor({0.f, 1.f, 2.f, 3.f, 0.f, 2.f, 4.f, 6.f}).view({2, 4, 1});
  auto t_hat = torch::tensor({1.f, 2.f}).view({2, 1}).requires_grad_(true);
  auto loss = loss_infoboost(s, t_hat, 1.0, 2.0, InfoEstimator::Consensus);
  EXPECT_NEAR(loss.item<float>(), 2.25f, 1e-6);
  loss.backward();
  // d var / d t_i = (s_i - mean) * s'_i: traj 0 (1 - 2.5) * 1 = -1.5, traj 1 (4 - 2.5) * 2 = 3;
  // minus their mean 0.75: -2.25 and +2.25 (they sum to 0: no common shift).
  EXPECT_NEAR(t_hat.grad()[0][0].item<float>(), -2.25f, 1e-5);
  EXPECT_NEAR(t_hat.grad()[1][0].item<float>(), 2.25f, 1e-5);
}

TEST(LossInfoboost, EstimatorNames) {
  EXPECT_EQ(parse_info_estimator("difference"), InfoEstimator::Difference);
  EXPECT_EQ(info_estimator_name(parse_info_estimator("consensus")), "consensus");
  EXPECT_EQ(info_estimator_name(parse_info_estimator("marginal")), "marginal");
  EXPECT_THROW(parse_info_estimator("ridge"), std::exception);
}

TEST(LossFitFc, IsTheCrossEntropyOfPAgainstNormalisedFc) {
  // One trajectory, one concept, T = 3: f^c (1, 3, 0) -> q (0.25, 0.75, 0);
  // p (0.5, 0.25, 0.25): −(0.25 ln 0.5 + 0.75 ln 0.25).
  auto fc = torch::tensor({1.f, 3.f, 0.f}).view({1, 1, 3});
  auto log_p = torch::tensor({0.5f, 0.25f, 0.25f}).log().view({1, 1, 3});
  EXPECT_NEAR(loss_fit_fc(log_p, fc).item<float>(), -(0.25 * std::log(0.5) + 0.75 * std::log(0.25)), 1e-6);
  // Summed over concepts, averaged over trajectories; a zero f^c row adds 0,
  // and p = 0 where q = 0 (padding) stays finite.
  auto fc2 = torch::tensor({1.f, 3.f, 0.f, 0.f, 0.f, 0.f}).view({2, 1, 3});
  auto lp2 = torch::tensor({0.5f, 0.25f, 0.25f, 1.f, 0.f, 0.f}).log().view({2, 1, 3});
  const float v = loss_fit_fc(lp2, fc2).item<float>();
  EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(v, -(0.25 * std::log(0.5) + 0.75 * std::log(0.25)) / 2, 1e-6);
}
