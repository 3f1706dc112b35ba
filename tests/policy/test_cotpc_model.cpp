// The CoTPC transformer against the reference implementation's own outputs
// (tests/policy/fixtures/cotpc_reference.pt, made by make_cotpc_fixture.py
// from SeanJia/CoTPC's src/model.py), its parameter counts against the
// reference's, and its attention masks by their effect.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>

#include "policy/model/cotpc_model.h"
#include "policy/model/policy_network.h"
#include "policy/training/policy_trainer.h"

using ig::policy::Cotpc;
using ig::policy::PolicyConfig;

namespace {

PolicyConfig reference_config(int64_t S, int64_t K, int64_t max_t = 141) {
  PolicyConfig c;
  c.arch = K > 0 ? "cotpc" : "dt";
  c.state_dim = S;
  c.num_keys = K;
  c.max_timestep = max_t;
  return c;
}

// The fixture's configuration (make_cotpc_fixture.py).
PolicyConfig fixture_config() {
  PolicyConfig c = reference_config(7, 2, 25);
  c.action_dim = 3;
  c.context = 10;
  c.embed = 32;
  c.layers = 2;
  c.heads = 4;
  c.key_decoder_hidden = 16;
  return c;
}

c10::Dict<c10::IValue, c10::IValue> load_fixture() {
  std::ifstream f(std::string(IG_SOURCE_DIR) + "/tests/policy/fixtures/cotpc_reference.pt", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return torch::pickle_load(bytes).toGenericDict();
}

torch::Tensor get(const c10::Dict<c10::IValue, c10::IValue>& d, const std::string& k) {
  return d.at(k).toTensor();
}

void load_weights(torch::nn::Module& m, const c10::Dict<c10::IValue, c10::IValue>& d, const std::string& prefix) {
  torch::NoGradGuard ng;
  int n = 0;
  for (auto& p : m.named_parameters()) {
    ASSERT_TRUE(d.contains(prefix + p.key())) << "reference has no " << p.key();
    const auto w = get(d, prefix + p.key());
    ASSERT_EQ(w.sizes(), p.value().sizes()) << p.key();
    p.value().copy_(w);
    ++n;
  }
  EXPECT_EQ(n, 55);  // every reference weight tensor has a twin
}

// The fixture's training batch.
ig::policy::WindowBatch fixture_batch(const c10::Dict<c10::IValue, c10::IValue>& d) {
  ig::policy::WindowBatch b;
  b.states = get(d, "states");
  b.actions = get(d, "actions");
  b.timesteps = get(d, "timesteps");
  b.lengths = get(d, "lengths");
  b.key_cutoff = get(d, "cutoff");
  b.key_states = get(d, "key_targets");
  return b;
}

// A model in eval mode with every parameter drawn N(0, 0.1): position tables
// and key-state tokens non-zero, so masks and embeddings all matter.
Cotpc random_model(const PolicyConfig& c) {
  Cotpc m(c);
  {
    torch::NoGradGuard ng;
    for (auto& p : m->parameters()) p.normal_(0, 0.1);
  }
  m->eval();
  return m;
}

}  // namespace

TEST(Cotpc, ParameterCountsEqualTheReference) {
  // policy.md: counts without the global position table.
  EXPECT_EQ(Cotpc(reference_config(51, 2))->parameter_count_without_global_table(), 1029691);  // PickCube
  EXPECT_EQ(Cotpc(reference_config(55, 3))->parameter_count_without_global_table(), 1031871);  // StackCube
  EXPECT_EQ(Cotpc(reference_config(50, 3))->parameter_count_without_global_table(), 1029306);  // PegInsertionSide
  EXPECT_EQ(Cotpc(reference_config(43, 2))->parameter_count_without_global_table(), 1025587);  // TurnFaucet
  // The global table adds 128 x rows.
  ig::policy::PolicyNetwork net(reference_config(51, 2, 201));
  EXPECT_EQ(net.parameter_count(), 1029691 + 128 * 201);
}

TEST(Cotpc, ReferenceInitialisation) {
  torch::manual_seed(0);
  Cotpc m(reference_config(51, 2));
  for (auto& p : m->named_parameters()) {
    const auto& name = p.key();
    const auto& w = p.value();
    if (name.find("pos_emb") != std::string::npos) {
      EXPECT_EQ(w.abs().max().item<float>(), 0.f) << name;
    } else if (name.find("ln") != std::string::npos && name.find("weight") != std::string::npos) {
      EXPECT_EQ(w.min().item<float>(), 1.f) << name;
    } else if (name.find("bias") != std::string::npos) {
      EXPECT_EQ(w.abs().max().item<float>(), 0.f) << name;
    } else if (w.numel() > 10000) {
      EXPECT_NEAR(w.std().item<double>(), 0.02, 0.002) << name;
    }
  }
}

TEST(Cotpc, TrainingForwardAndLossMatchTheReference) {
  const auto d = load_fixture();
  ig::policy::PolicyNetwork net(fixture_config());
  load_weights(*net.transformer(), d, "weights/");
  net.module().train();
  const auto out = net.transformer()->forward(get(d, "states"), get(d, "actions"), get(d, "timesteps"), get(d, "cutoff"));
  EXPECT_TRUE(torch::allclose(out.actions, get(d, "act"), 1e-5, 1e-5)) << (out.actions - get(d, "act")).abs().max();
  EXPECT_TRUE(torch::allclose(out.key_states, get(d, "key_states"), 1e-5, 1e-5));
  const auto b = fixture_batch(d);
  const auto l = net.loss(b);
  EXPECT_NEAR(l.action.item<double>(), get(d, "action_loss").item<double>(), 1e-6);
  EXPECT_NEAR(l.key.item<double>(), get(d, "key_loss").item<double>(), 1e-6);
}

TEST(Cotpc, EvaluationForwardMatchesTheReference) {
  const auto d = load_fixture();
  ig::policy::PolicyNetwork net(fixture_config());
  load_weights(*net.transformer(), d, "after_step/");  // the fixture evaluates after its AdamW step
  net.module().eval();
  const auto a = net.act(get(d, "eval_states"), get(d, "eval_actions"), get(d, "eval_t"));
  EXPECT_TRUE(torch::allclose(a, get(d, "eval_last_action"), 1e-5, 1e-5)) << (a - get(d, "eval_last_action")).abs().max();
}

TEST(Cotpc, ForwardLastEqualsTheLastRowOfTheFullForward) {
  torch::manual_seed(1);
  PolicyConfig c = fixture_config();
  Cotpc m = random_model(c);
  for (int64_t L : {1, 4, 10}) {
    const auto s = torch::randn({2, L, c.state_dim});
    const auto a = torch::randn({2, L, c.action_dim});
    const auto t = torch::tensor({0, 3}, torch::kLong);
    const auto full = m->forward(s, a, t, torch::full({2}, 2 * (L - 1), torch::kLong));
    const auto last = m->forward_last(s, a, t);
    EXPECT_TRUE(torch::allclose(last.actions.squeeze(1), full.actions.select(1, L - 1), 1e-5, 1e-6)) << "L " << L;
  }
}

TEST(Cotpc, MasksHideWhatTheReferenceHides) {
  torch::manual_seed(2);
  PolicyConfig c = fixture_config();
  Cotpc m = random_model(c);
  const int64_t L = c.context;
  auto s = torch::randn({1, L, c.state_dim});
  auto a = torch::randn({1, L, c.action_dim});
  const auto t = torch::zeros({1}, torch::kLong);
  const auto r = torch::full({1}, 6, torch::kLong);  // key-state tokens see slots 0..6 = s_0..s_3
  const auto base = m->forward(s, a, t, r);
  // A change at s_4 and later: key states unchanged (beyond the cut-off);
  // actions before step 4 unchanged (causal); actions from step 4 changed.
  auto s2 = s.clone();
  s2.slice(1, 4).add_(1.0);
  const auto out = m->forward(s2, a, t, r);
  EXPECT_TRUE(torch::equal(out.key_states, base.key_states));
  EXPECT_TRUE(torch::equal(out.actions.slice(1, 0, 4), base.actions.slice(1, 0, 4)));
  EXPECT_FALSE(torch::allclose(out.actions.slice(1, 4), base.actions.slice(1, 4)));
  // A change at s_3 (inside the cut-off) reaches the key states, and so every
  // action from step 0 on (s/a tokens see the key-state tokens).
  auto s3 = s.clone();
  s3.select(1, 3).add_(1.0);
  const auto out3 = m->forward(s3, a, t, r);
  EXPECT_FALSE(torch::allclose(out3.key_states, base.key_states));
  EXPECT_FALSE(torch::allclose(out3.actions.select(1, 0), base.actions.select(1, 0)));
  // The window's last action is never an input.
  auto a2 = a.clone();
  a2.select(1, L - 1).add_(1.0);
  EXPECT_TRUE(torch::equal(m->forward(s, a2, t, r).actions, base.actions));
}

TEST(Cotpc, KeyGateLetsNoActionReadALaterStep) {
  torch::manual_seed(3);
  PolicyConfig c = fixture_config();
  const int64_t L = c.context;
  const auto s = torch::randn({1, L, c.state_dim});
  const auto a = torch::randn({1, L, c.action_dim});
  const auto t0 = torch::zeros({1}, torch::kLong);
  // Does the action at step t change when the states after t change?
  const auto reads_later = [&](Cotpc& m, int64_t r, int64_t t) {
    const auto cut = torch::full({1}, r, torch::kLong);
    auto s2 = s.clone();
    s2.slice(1, t + 1).add_(1.0);
    return !torch::allclose(m->forward(s2, a, t0, cut).actions.select(1, t), m->forward(s, a, t0, cut).actions.select(1, t));
  };
  Cotpc reference = random_model(c);
  EXPECT_TRUE(reads_later(reference, 6, 1));  // the reference's masks: step 1 reads s_2, s_3 through the key states
  c.key_gate = true;
  torch::manual_seed(3);
  Cotpc gated = random_model(c);
  for (int64_t r : {int64_t{0}, int64_t{6}, 2 * (L - 1)})
    for (int64_t t = 0; t < L - 1; ++t) EXPECT_FALSE(reads_later(gated, r, t)) << "r " << r << " t " << t;
  // Before the cut-off the key-state tokens reach no action; from it on they do.
  const auto cut = torch::full({1}, 6, torch::kLong);
  const auto base = gated->forward(s, a, t0, cut);
  {
    torch::NoGradGuard ng;
    auto tokens = gated->named_parameters()["key_state_pos_emb"];
    tokens.add_(torch::randn_like(tokens));  // not a constant: the blocks' LayerNorms remove that
  }
  const auto moved = gated->forward(s, a, t0, cut);
  EXPECT_TRUE(torch::equal(moved.actions.slice(1, 0, 3), base.actions.slice(1, 0, 3)));
  EXPECT_FALSE(torch::allclose(moved.actions.slice(1, 3), base.actions.slice(1, 3)));
  // A rollout's call acts at the cut-off itself (its current state).
  for (int64_t n : {int64_t{1}, int64_t{4}, L}) {
    const auto full = gated->forward(s.slice(1, 0, n), a.slice(1, 0, n), t0, torch::full({1}, 2 * (n - 1), torch::kLong));
    const auto last = gated->forward_last(s.slice(1, 0, n), a.slice(1, 0, n), t0);
    EXPECT_TRUE(torch::allclose(last.actions.squeeze(1), full.actions.select(1, n - 1), 1e-5, 1e-6)) << "L " << n;
  }
}

TEST(Cotpc, DtHasNoKeyStateTokens) {
  PolicyConfig c = reference_config(51, 0);
  Cotpc m(c);
  // PickCube's count less the key-state tokens (256) and head (46,131).
  EXPECT_EQ(m->parameter_count_without_global_table(), 1029691 - 256 - 46131);
  const auto out = m->forward(torch::randn({2, 60, 51}), torch::randn({2, 60, 8}), torch::zeros({2}, torch::kLong),
                              torch::zeros({2}, torch::kLong));
  EXPECT_FALSE(out.key_states.defined());
  EXPECT_EQ(out.actions.sizes(), (std::vector<int64_t>{2, 60, 8}));
}

TEST(Cotpc, OneAdamWStepMatchesTheReference) {
  // The reference's configure_adamw_optimizers with lr 1e-3, weight decay
  // 0.1 (so the decay groups matter), betas (0.9, 0.95), one step.
  const auto d = load_fixture();
  PolicyConfig c = fixture_config();
  c.lr = 1e-3;
  c.weight_decay = 0.1;
  ig::policy::PolicyNetwork net(c);
  load_weights(*net.transformer(), d, "weights/");
  net.module().train();
  auto opt = ig::policy::make_optimizer(net, c);
  const auto b = fixture_batch(d);
  opt->zero_grad();
  net.loss(b).total.backward();
  opt->step();
  for (auto& p : net.transformer()->named_parameters()) {
    const auto want = get(d, "after_step/" + p.key());
    EXPECT_TRUE(torch::allclose(p.value(), want, 1e-5, 1e-6)) << p.key() << " " << (p.value() - want).abs().max();
  }
}
