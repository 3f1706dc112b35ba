// Gradients flow from every loss back to KSL-Net's logits, and match central
// finite differences (double precision) through softmax -> soft index ->
// interpolation.
#include <gtest/gtest.h>

#include <functional>

#include "ground/ksl/fc_smoothing.h"
#include "ground/losses/loss_compat.h"
#include "ground/losses/loss_entropy.h"
#include "ground/losses/loss_fit_fc.h"
#include "ground/losses/loss_infoboost.h"
#include "ground/losses/loss_order.h"
#include "ground/ksl/soft_index.h"

using namespace ig::ground;

namespace {

using LossFn = std::function<torch::Tensor(const torch::Tensor& log_p, const torch::Tensor& t_hat)>;

// Max |analytic - numeric| relative to max |numeric| over all logits.
double check_gradient(const LossFn& f, torch::Tensor logits) {
  logits = logits.to(torch::kDouble).detach().requires_grad_(true);
  auto eval = [&](const torch::Tensor& z) {
    auto lp = torch::log_softmax(z, -1);
    return f(lp, soft_index(lp.exp()));
  };
  eval(logits).backward();
  auto g = logits.grad().clone();
  auto num = torch::zeros_like(g);
  const double h = 1e-6;
  auto flat = logits.detach().clone().view(-1);
  auto numf = num.view(-1);
  for (int64_t j = 0; j < flat.numel(); ++j) {
    auto zp = flat.clone(), zm = flat.clone();
    zp[j] += h;
    zm[j] -= h;
    const double fp = eval(zp.view(logits.sizes())).item<double>();
    const double fm = eval(zm.view(logits.sizes())).item<double>();
    numf[j] = (fp - fm) / (2 * h);
  }
  EXPECT_GT(num.abs().max().item<double>(), 1e-6) << "loss has no gradient at this point";
  return (g - num).abs().max().item<double>() / num.abs().max().item<double>();
}

}  // namespace

class LossGradients : public ::testing::Test {
 protected:
  void SetUp() override { torch::manual_seed(3); }
  torch::Tensor logits = torch::randn({3, 2, 7});
};

TEST_F(LossGradients, Compat) {
  auto fc = torch::rand({3, 2, 7}, torch::kDouble) * 3;
  EXPECT_LT(check_gradient([&](auto&, auto& t) { return loss_compat(fc, t); }, logits), 1e-5);
}

TEST_F(LossGradients, Infoboost) {
  auto s = torch::randn({3, 7, 4}, torch::kDouble);
  // Times at t̂ - dt must stay inside [0, T-1] for a non-zero gradient.
  EXPECT_LT(check_gradient([&](auto&, auto& t) { return loss_infoboost(s, t, 0.5, 1.5); }, logits), 1e-5);
}

TEST_F(LossGradients, InfoboostDifference) {
  auto s = torch::randn({3, 7, 4}, torch::kDouble);
  EXPECT_LT(check_gradient([&](auto&, auto& t) { return loss_infoboost(s, t, 0.5, 1.5, InfoEstimator::Difference); },
                           logits),
            1e-5);
}

TEST_F(LossGradients, InfoboostConsensus) {
  // Its gradient is that of the spread at t − mean(t) + c with c held at the
  // evaluation point's mean (the common shift carries no gradient).
  auto s = torch::randn({3, 7, 4}, torch::kDouble);
  const auto c = soft_index(torch::softmax(logits.to(torch::kDouble), -1)).mean(0, true).detach();
  auto consensus = [&](auto&, auto& t) { return loss_infoboost(s, t, 0.5, 1.5, InfoEstimator::Consensus); };
  auto pinned = [&](auto&, auto& t) { return batch_state_variance(s, t - t.mean(0, true) + c); };
  EXPECT_LT(check_gradient(pinned, logits), 1e-5);
  // The same analytic gradient as the pinned form (checked above against finite differences).
  auto z = logits.to(torch::kDouble).detach().requires_grad_(true);
  auto t = soft_index(torch::softmax(z, -1));
  consensus(z, t).backward();
  auto g1 = z.grad().clone();
  z.grad().zero_();
  auto t2 = soft_index(torch::softmax(z, -1));
  pinned(z, t2).backward();
  EXPECT_TRUE(torch::allclose(g1, z.grad(), 1e-9, 1e-12));
}

TEST_F(LossGradients, FitFc) {
  auto fc = torch::rand({3, 2, 7}, torch::kDouble) * 3;
  EXPECT_LT(check_gradient([&](auto& lp, auto&) { return loss_fit_fc(lp, fc); }, logits), 1e-5);
}

TEST_F(LossGradients, CompatOnSmoothedFc) {
  // The annealed smoothing changes what comp reads, not how its gradient flows.
  auto fc = torch::rand({3, 2, 7}, torch::kDouble) * 3;
  auto sm = smooth_over_time(fc, torch::ones({3, 7}, torch::kDouble), 1.5);
  EXPECT_LT(check_gradient([&](auto&, auto& t) { return loss_compat(sm, t); }, logits), 1e-5);
}

TEST_F(LossGradients, Entropy) {
  EXPECT_LT(check_gradient([&](auto& lp, auto&) { return loss_entropy(lp); }, logits), 1e-5);
}

TEST_F(LossGradients, Order) {
  // A large margin makes every hinge active.
  EXPECT_LT(check_gradient([&](auto&, auto& t) { return loss_order(t, 4.0); }, logits), 1e-5);
}
