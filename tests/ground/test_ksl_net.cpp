// KSL-Net: shapes, a distribution per (trajectory, concept), registered
// parameters, dropout only in training, and the first-layer factorisation
// (per-step conv + per-concept bias) equal to convolving the concatenated
// (Q+P+3)xT input whose embedding channels extend into the padding.
#include <gtest/gtest.h>

#include "ground/ksl/ksl_net.h"

using namespace ig::ground;

namespace {
KslNetOptions small() {
  KslNetOptions o;
  o.state_dim = 4;
  o.concept_dim = 3;
  o.length = 9;
  o.width = 8;
  o.conv_layers = 2;
  o.kernel = 3;
  o.mlp_width = 16;
  return o;
}
}  // namespace

TEST(KslNet, ShapesAndSoftmax) {
  torch::manual_seed(0);
  KslNet net(small());
  net->eval();
  auto logits = net->forward(torch::randn({5, 9, 4}), torch::randn({2, 3}));
  ASSERT_EQ(logits.sizes(), (std::vector<int64_t>{5, 2, 9}));
  auto p = torch::softmax(logits, -1);
  EXPECT_TRUE(torch::allclose(p.sum(-1), torch::ones({5, 2}), 1e-5, 1e-6));
  // Different concepts give different distributions for the same trajectory.
  EXPECT_GT((p.select(1, 0) - p.select(1, 1)).abs().max().item<float>(), 1e-4);
}

TEST(KslNet, RegisteredParametersAndDropout) {
  torch::manual_seed(0);
  KslNet net(small());
  std::set<std::string> names;
  for (const auto& kv : net->named_parameters()) names.insert(kv.key());
  for (const char* n : {"state_conv.weight", "state_conv.bias", "concept_proj.weight", "convs.0.weight",
                        "fc1.weight", "fc2.weight", "fc2.bias"})
    EXPECT_TRUE(names.count(n)) << n;
  // (4+3)*8*3 + 8 + 3*8 + 8*8*3 + 8 + 8*16 + 16 + 16*9 + 9
  EXPECT_EQ(net->parameter_count(), 168 + 8 + 24 + 192 + 8 + 128 + 16 + 144 + 9);
  auto x = torch::randn({3, 9, 4});
  auto e = torch::randn({2, 3});
  net->eval();
  EXPECT_TRUE(torch::equal(net->forward(x, e), net->forward(x, e)));
  net->train();
  EXPECT_FALSE(torch::equal(net->forward(x, e), net->forward(x, e)));
}

TEST(KslNet, FirstLayerEqualsConcatenatedConvolution) {
  torch::manual_seed(1);
  auto o = small();
  o.conv_layers = 1;
  KslNet net(o);
  const int64_t B = 2, K = 2, T = o.length, Q = o.state_dim, P = o.concept_dim, k = o.kernel, W = o.width;
  auto x = torch::randn({B, T, Q});
  auto e = torch::randn({K, P});
  // Reference: one conv over [states+position | e_k] with e_k's kernel taps
  // each W_e / k, input padded with zeros for the per-step channels and
  // with e_k for the embedding channels.
  auto params = net->named_parameters();
  auto ws = params["state_conv.weight"];  // [W, Q+3, k]
  auto bs = params["state_conv.bias"];
  auto we = params["concept_proj.weight"];  // [W, P]
  auto w_full = torch::cat({ws, (we / k).unsqueeze(-1).expand({W, P, k})}, 1);
  auto u = torch::linspace(0, 1, T);
  auto pos = torch::stack({u, torch::sin(M_PI * u), torch::cos(M_PI * u)});
  torch::NoGradGuard ng;
  net->eval();
  auto logits = net->forward(x, e);  // [B, K, T]
  for (int64_t b = 0; b < B; ++b)
    for (int64_t c = 0; c < K; ++c) {
      auto steps = torch::cat({x[b].t(), pos}, 0);                    // [Q+3, T]
      steps = torch::constant_pad_nd(steps, {k / 2, k / 2}, 0.0);    // zero padding
      auto emb = e[c].unsqueeze(-1).expand({P, T + 2 * (k / 2)});    // e_k at every step
      auto in = torch::cat({steps, emb}, 0).unsqueeze(0);            // [1, Q+3+P, T+k-1]
      auto h = torch::relu(torch::conv1d(in, w_full, bs)).squeeze(0);  // [W, T]
      auto pooled = std::get<0>(h.max(1));
      auto z = torch::relu(torch::matmul(params["fc1.weight"], pooled) + params["fc1.bias"]);
      auto ref = torch::matmul(params["fc2.weight"], z) + params["fc2.bias"];
      EXPECT_TRUE(torch::allclose(logits[b][c], ref, 1e-5, 1e-5)) << "b=" << b << " k=" << c;
    }
}

// The conv head: per-step logits, so any length; a trajectory's logits do
// not depend on how far its batch is padded, and steps past its end get
// p = 0.
TEST(KslNet, ConvHeadIsIndependentOfPadding) {
  torch::manual_seed(2);
  auto o = small();
  o.head = KslHead::Conv;
  KslNet net(o);
  net->eval();
  torch::NoGradGuard ng;
  auto e = torch::randn({2, 3});
  auto a = torch::randn({1, 6, 4});  // a 6-step trajectory
  auto b = torch::randn({1, 11, 4});
  auto alone = net->forward(a, e, torch::tensor({6}, torch::kLong));  // [1, 2, 6]
  // The same trajectory in a batch padded to 11 steps (zeros past its end).
  auto padded = torch::cat({torch::cat({a, torch::zeros({1, 5, 4})}, 1), b}, 0);
  auto both = net->forward(padded, e, torch::tensor({6, 11}, torch::kLong));  // [2, 2, 11]
  EXPECT_TRUE(torch::allclose(both[0].narrow(1, 0, 6), alone[0], 1e-5, 1e-5));
  auto p = torch::softmax(both, -1);
  EXPECT_LT(p[0].narrow(1, 6, 5).max().item<float>(), 1e-12);
  EXPECT_TRUE(torch::allclose(p.sum(-1), torch::ones({2, 2}), 1e-5, 1e-6));
  // Without lengths every step counts, and the lengths form with all T agrees.
  EXPECT_TRUE(torch::allclose(net->forward(b, e), net->forward(b, e, torch::tensor({11}, torch::kLong)), 1e-5, 1e-5));
  // The mlp head refuses lengths; parse and names.
  KslNet mlp(small());
  EXPECT_THROW(mlp->forward(torch::randn({1, 9, 4}), e, torch::tensor({9}, torch::kLong)), std::exception);
  EXPECT_EQ(parse_ksl_head("conv"), KslHead::Conv);
  EXPECT_EQ(ksl_head_name(KslHead::Mlp), "mlp");
  EXPECT_THROW(parse_ksl_head("attention"), std::exception);
}
