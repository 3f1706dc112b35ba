// Policy training on real demonstrations: data choice, key-state targets,
// window sampling, the learning-rate schedule, overfitting one batch,
// checkpoints (resume equality, corruption) -- with real demo and keys files.
#include <gtest/gtest.h>
#include <omp.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/files/json_file.h"
#include "core/progress.h"
#include "data/demo_file.h"
#include "nn/compute_threads.h"
#include "policy/checkpoint.h"
#include "policy/training/cutoff_probe.h"
#include "policy/training/data_parallel.h"
#include "policy/training/policy_trainer.h"
#include "policy/training/schedule_overrides.h"
#include "policy/training/training_data.h"
#include "policy/training/training_schedule.h"
#include "policy_test_data.h"
#include "../support/temp_dir.h"

namespace fs = std::filesystem;
using namespace ig::policy;

namespace {

using Scratch = ig::test::TempDir;

// A small transformer (the reference architecture, narrower) so tests take seconds.
PolicyConfig small(const std::string& arch) {
  PolicyConfig c;
  c.arch = arch;
  c.context = 20;
  c.embed = 32;
  c.layers = 2;
  c.heads = 4;
  c.batch = 8;
  c.steps = 12;
  c.warmup_steps = 3;
  c.bc_hidden = {32, 32};
  return c;
}

PolicyTrainOptions options(const std::string& arch, const std::string& out) {
  PolicyTrainOptions o;
  o.config = small(arch);
  o.out_dir = out;
  o.checkpoint_every = 4;
  o.threads = 1;
  return o;
}

void expect_same_weights(PolicyNetwork& a, PolicyNetwork& b) {
  auto pa = a.module().named_parameters(), pb = b.module().named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& p : pa) EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
}

// The loss on `batch` before the first and after the last of `steps` optimiser steps.
std::pair<double, double> first_and_last_loss(PolicyNetwork& net, torch::optim::Optimizer& opt,
                                              const WindowBatch& batch, int steps) {
  double first = 0, last = 0;
  for (int i = 0; i < steps; ++i) {
    const auto l = net.loss(batch);
    if (i == 0) first = l.total.item<double>();
    last = l.total.item<double>();
    opt.zero_grad();
    l.total.backward();
    opt.step();
  }
  return {first, last};
}

class PolicyTraining : public ::testing::Test {
 protected:
  void SetUp() override { ig::Progress::set_quiet(true); }
  const ig::test::PolicyTestData& data = ig::test::policy_test_data();
};

}  // namespace

TEST(TrainingSchedule, LearningRateIsTheReferences) {
  // Linear warm-up from 0, cosine to 0 floored at 0.1 (reference train_utils.py).
  EXPECT_DOUBLE_EQ(lr_multiplier(0, 1000, 11000, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(lr_multiplier(500, 1000, 11000, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(lr_multiplier(1000, 1000, 11000, 0.1), 1.0);
  EXPECT_NEAR(lr_multiplier(6000, 1000, 11000, 0.1), 0.5, 1e-12);  // half way through the cosine
  EXPECT_NEAR(lr_multiplier(3000, 1000, 11000, 0.1), 0.5 * (1 + std::cos(M_PI * 0.2)), 1e-12);
  EXPECT_DOUBLE_EQ(lr_multiplier(10000, 1000, 11000, 0.1), 0.1);  // the floor
  EXPECT_THROW(training_schedule("fast"), ig::Error);
  EXPECT_EQ(training_schedule("reference").steps, 1600000);
  EXPECT_EQ(training_schedule("reference").batch, 256);
  EXPECT_EQ(training_schedule("cpu-long").steps, 2 * training_schedule("cpu").steps);
  EXPECT_EQ(training_schedule("cpu-long").batch, training_schedule("cpu").batch);
}

TEST(ScheduleOverrides, NameWhatARunSetAwayFromItsSchedule) {
  PolicyConfig c;
  c.arch = "cotpc";
  c.state_dim = 43;  // data dimensions are not choices
  c.num_keys = 2;
  c.max_timestep = 141;
  const auto& cpu = training_schedule("cpu");
  c.steps = cpu.steps;
  c.batch = cpu.batch;
  c.warmup_steps = cpu.warmup;
  EXPECT_TRUE(schedule_overrides(c, "cpu", 500).empty());
  c.key_loss_weight = 0;
  c.lr = 2.5e-4;
  c.warmup_steps = 100;
  EXPECT_EQ(schedule_overrides(c, "cpu", 500),
            (std::vector<std::string>{"key-loss-weight 0", "lr 0.00025", "warmup 100"}));
  EXPECT_EQ(schedule_overrides(c, "cpu", 200).back(), "num-demos 200");
  c.causal_action_loss = true;  // a field the defaults do not even write
  EXPECT_EQ(schedule_overrides(c, "cpu", 500),
            (std::vector<std::string>{"causal-action-loss true", "key-loss-weight 0", "lr 0.00025", "warmup 100"}));
  c.causal_action_loss = false;
  // Checkpoints from before schedules were recorded: steps, batch and warm-up are not compared.
  EXPECT_EQ(schedule_overrides(c, "", 500), (std::vector<std::string>{"key-loss-weight 0", "lr 0.00025"}));
  // Fields an arch does not use never count: DT has no key-state loss, a transformer no BC widths.
  c.arch = "dt";
  c.num_keys = 0;
  c.bc_hidden = {512, 512};
  EXPECT_EQ(schedule_overrides(c, "cpu", 500), (std::vector<std::string>{"lr 0.00025", "warmup 100"}));
  c.arch = "bc";
  c.embed = 64;
  EXPECT_EQ(schedule_overrides(c, "cpu", 500),
            (std::vector<std::string>{"bc-hidden 512,512", "lr 0.00025", "warmup 100"}));
}

TEST(ChooseDemos, SeededPermutationAndBalance) {
  EXPECT_EQ(choose_demos(5, 500, 0, {}), (std::vector<int64_t>{0, 1, 2, 3, 4}));
  const auto a = choose_demos(100, 10, 0, {}), b = choose_demos(100, 10, 0, {}), c = choose_demos(100, 10, 1, {});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(std::set<int64_t>(a.begin(), a.end()).size(), 10u);
  // Groups (TurnFaucet's faucet models): an even share from each.
  std::vector<std::string> g;
  for (int i = 0; i < 100; ++i) g.push_back("model" + std::to_string(i % 4));
  const auto chosen = choose_demos(100, 10, 0, g);
  std::map<std::string, int> per;
  for (auto i : chosen) per[g[static_cast<size_t>(i)]]++;
  EXPECT_EQ(per["model0"], 3);
  EXPECT_EQ(per["model1"], 3);
  EXPECT_EQ(per["model2"], 2);
  EXPECT_EQ(per["model3"], 2);
}

TEST_F(PolicyTraining, KeyStatesAreTheObservationsAtTheKeys) {
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  EXPECT_EQ(d.task, "PickCube");
  EXPECT_EQ(d.state_dim, 51);
  EXPECT_EQ(d.action_dim, 8);
  EXPECT_EQ(d.num_keys, 5);
  ASSERT_EQ(d.demos.size(), 6u);
  const auto keys = ig::read_keys(data.keys);
  for (const auto& p : d.demos) {
    const auto& tk = keys.trajectories[static_cast<size_t>(p.file_index)];
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(p.key_indices[static_cast<size_t>(k)], tk.keys[static_cast<size_t>(k)].index);
      for (int64_t s = 0; s < 51; ++s) EXPECT_EQ(p.key_states.at(k, s), p.obs.at(tk.keys[static_cast<size_t>(k)].index, s));
    }
  }
  EXPECT_EQ(load_training_data(data.demos, data.keys, 3, 0).demos.size(), 3u);
}

TEST_F(PolicyTraining, AllStatesMakesEveryStateAKeyState) {
  const auto d = load_training_data(data.demos, kAllStates, 500, 0);
  EXPECT_EQ(d.keys_method, "all-states");
  ASSERT_EQ(d.demos.size(), 6u);
  // K is the longest trajectory's obs count; a shorter one repeats its final state.
  int64_t longest = 0;
  for (const auto& p : d.demos) longest = std::max(longest, p.obs.dim(0));
  EXPECT_EQ(d.num_keys, longest);
  bool some_shorter = false;
  for (const auto& p : d.demos) {
    const int64_t last = p.obs.dim(0) - 1;
    some_shorter = some_shorter || last + 1 < longest;
    ASSERT_EQ(p.key_states.dim(0), longest);
    for (int64_t k = 0; k < longest; ++k) {
      EXPECT_EQ(p.key_indices[static_cast<size_t>(k)], std::min(k, last));
      for (int64_t s = 0; s < 51; ++s) ASSERT_EQ(p.key_states.at(k, s), p.obs.at(std::min(k, last), s)) << k;
    }
  }
  EXPECT_TRUE(some_shorter) << "the test demos should differ in length";
  // A CoTPC on them has one key-state token per state and learns.
  PolicyConfig c = complete_config(small("cotpc"), d);
  EXPECT_EQ(c.num_keys, longest);
  torch::manual_seed(0);
  PolicyNetwork net(c);
  auto opt = make_optimizer(net, c);
  WindowSampler sampler(d, c.context, 0);
  const auto [first, last] = first_and_last_loss(net, *opt, net.sample(sampler), 60);
  EXPECT_LT(last, 0.5 * first) << first << " -> " << last;
}

TEST_F(PolicyTraining, CutoffProbeSeesLaterStepsOnlyThroughKeyStateTokens) {
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  constexpr int64_t kWindows = 12;
  for (const std::string arch : {"dt", "cotpc"}) {
    PolicyConfig c = complete_config(small(arch), d);
    torch::manual_seed(1);
    PolicyNetwork net(c);
    {  // away from the initialisation (key-state tokens and position tables start at exactly 0)
      torch::NoGradGuard g;
      for (auto& p : net.module().parameters()) p.normal_(0, 0.3);
    }
    const auto r = probe_key_cutoff(net, d, kWindows, 0);
    EXPECT_EQ(r.windows, kWindows);
    EXPECT_GT(r.steps, kWindows);
    if (arch == "dt") {  // no key-state tokens: nothing after the step is seen, whatever the cut-off
      EXPECT_NEAR(r.whole_window, r.causal, 1e-5 * r.causal);
      EXPECT_NEAR(r.training_cutoffs, r.causal, 1e-5 * r.causal);
      continue;
    }
    // (10x the tolerance the equalities here allow float rounding)
    EXPECT_GT(std::abs(r.whole_window - r.causal), 1e-4 * r.causal) << "later steps must reach the action";
    // The causal figure by another route: the training form on the whole
    // window with the cut-off at the step's own state (r = 2t), read at t.
    torch::NoGradGuard g;
    WindowSampler sampler(d, c.context, 0);
    const auto w = sampler.windows(kWindows);
    const int64_t L = w.states.size(1);
    double sum = 0, n = 0;
    for (int64_t t = 0; t < L; ++t) {
      const auto out = net.transformer()->forward(w.states, w.actions, w.timesteps,
                                                  torch::full({kWindows}, 2 * t, torch::kLong));
      const auto valid = (w.lengths > t).to(torch::kFloat);
      sum += ((out.actions.select(1, t) - w.actions.select(1, t)).pow(2).mean(-1) * valid).sum().item<double>();
      n += valid.sum().item<double>();
    }
    EXPECT_EQ(static_cast<int64_t>(n), r.steps);
    EXPECT_NEAR(sum / n, r.causal, 1e-5 * r.causal);
  }
  PolicyNetwork bc(complete_config(small("bc"), d));
  EXPECT_THROW(probe_key_cutoff(bc, d, 4, 0), ig::Error);
}

// The options away from the reference (--causal-action-loss, --key-gate) are
// stored only when set, so reference configs are byte for byte those written
// before them (run identities, resumes); cotpc only; one at a time.
TEST(PolicyConfigJson, OptionsAwayFromTheReferenceAreStoredOnlyWhenSet) {
  struct Option {
    std::string field, flag;
    bool PolicyConfig::*member;
  };
  const std::vector<Option> options = {{"causal_action_loss", "causal-action-loss", &PolicyConfig::causal_action_loss},
                                       {"key_gate", "key-gate", &PolicyConfig::key_gate}};
  PolicyConfig reference;
  reference.state_dim = 4;
  reference.num_keys = 2;
  reference.max_timestep = 10;
  for (const auto& o : options) {
    PolicyConfig c = reference;
    EXPECT_FALSE(to_json(c).contains(o.field));
    EXPECT_FALSE(policy_config_from_json(to_json(c), "x.json").*o.member);
    c.*o.member = true;
    EXPECT_TRUE(to_json(c).at(o.field).get<bool>());
    EXPECT_TRUE(policy_config_from_json(to_json(c), "x.json").*o.member);
    EXPECT_EQ(schedule_overrides(c, "", 500), (std::vector<std::string>{o.flag + " true"}));
    auto bad = to_json(c);
    bad[o.field] = "yes";
    EXPECT_THROW(policy_config_from_json(bad, "x.json"), ig::Error) << o.field;
    c.arch = "dt";
    c.num_keys = 0;
    EXPECT_THROW(validate(c), ig::Error) << o.field;  // only cotpc has key-state tokens
  }
  PolicyConfig both = reference;
  both.causal_action_loss = both.key_gate = true;
  EXPECT_THROW(validate(both), ig::Error);
}

TEST_F(PolicyTraining, CausalActionLossTrainsOnlyStepsTheCutOffHasReached) {
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  PolicyConfig c = complete_config(small("cotpc"), d);
  torch::manual_seed(2);
  PolicyNetwork reference(c);
  c.causal_action_loss = true;
  torch::manual_seed(2);  // the same initial weights
  PolicyNetwork causal(c);
  WindowSampler sampler(d, c.context, 0);
  auto b = sampler.windows(6);
  torch::NoGradGuard g;
  const auto action_loss = [&](PolicyNetwork& net, const WindowBatch& w) { return net.loss(w).action.item<double>(); };
  // r = 0: every step is kept with weight 1, the reference's loss.
  b.key_cutoff.fill_(0);
  EXPECT_NEAR(action_loss(causal, b), action_loss(reference, b), 1e-7);
  // r = 6 (state slot of t = 3): only steps t >= 3 count, each window's
  // weighted by its valid steps / its kept steps (computed here from the
  // forward's per-step errors, by hand).
  b.key_cutoff.fill_(6);
  const auto out = causal.transformer()->forward(b.states, b.actions, b.timesteps, b.key_cutoff);
  const auto per_step = (out.actions - b.actions).pow(2).mean(-1);
  const int64_t B = b.states.size(0), L = b.states.size(1);
  double expected = 0;
  for (int64_t w = 0; w < B; ++w) {
    const int64_t n = b.lengths[w].item<int64_t>(), kept = std::max<int64_t>(0, n - 3);
    for (int64_t t = 3; t < n; ++t)
      expected += per_step[w][t].item<double>() * static_cast<double>(n) / static_cast<double>(kept);
  }
  expected /= static_cast<double>(B * L);
  EXPECT_NEAR(action_loss(causal, b), expected, 1e-6 * expected);
  EXPECT_GT(std::abs(action_loss(reference, b) - expected), 1e-4 * expected);  // the reference counts t < 3 too
}

TEST_F(PolicyTraining, KeysForOtherDemosAreAnError) {
  Scratch s("keys_other");
  auto j = ig::read_json(data.keys);
  auto wrong_length = j;
  wrong_length["trajectories"][1]["length"] = wrong_length["trajectories"][1]["length"].get<int>() + 1;
  ig::write_json_atomic(s / "len.json", wrong_length);
  auto fewer = j;
  fewer["trajectories"].erase(fewer["trajectories"].begin());
  ig::write_json_atomic(s / "fewer.json", fewer);
  auto ids = j;
  ids["trajectories"][2]["episode_id"] = 999;
  ig::write_json_atomic(s / "ids.json", ids);
  for (const auto& [file, field] : std::vector<std::pair<std::string, std::string>>{
           {"len.json", "trajectories[1].length"}, {"fewer.json", "trajectories"}, {"ids.json", "trajectories[2].episode_id"}}) {
    try {
      load_training_data(data.demos, s / file, 500, 0);
      ADD_FAILURE() << file << " accepted";
    } catch (const ig::Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(s / file), std::string::npos) << msg;
      EXPECT_NE(msg.find(field), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

TEST_F(PolicyTraining, WindowsFollowTheReferenceSampling) {
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  WindowSampler a(d, 20, 7), b(d, 20, 7);
  for (int rep = 0; rep < 5; ++rep) {
    const auto w = a.windows(16), w2 = b.windows(16);
    EXPECT_TRUE(torch::equal(w.states, w2.states));  // seeded
    EXPECT_EQ(w.states.size(1), w.lengths.max().item<int64_t>());  // padded to the longest window
    for (int64_t i = 0; i < 16; ++i) {
      const int64_t n = w.lengths[i].item<int64_t>(), t = w.timesteps[i].item<int64_t>();
      const int64_t r = w.key_cutoff[i].item<int64_t>();
      EXPECT_EQ(r % 2, 0);
      EXPECT_GE(r, 0);
      EXPECT_LE(r, 38);
      // The window is a slice of one demo starting at t, never reaching its last obs.
      bool found = false;
      for (const auto& p : d.demos) {
        if (t + n > p.length()) continue;
        if (n < std::min<int64_t>(p.length(), 20)) continue;
        const auto obs = torch::from_blob(const_cast<float*>(p.obs.row(t)), {n, 51});
        if (torch::equal(obs, w.states[i].slice(0, 0, n))) found = true;
      }
      EXPECT_TRUE(found) << "window " << i;
      if (n < w.states.size(1)) EXPECT_EQ(w.states[i].slice(0, n).abs().max().item<float>(), 0.f);
    }
  }
}

TEST_F(PolicyTraining, OverfitsOneBatch) {
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  for (const std::string arch : {"cotpc", "dt", "bc"}) {
    PolicyConfig c = complete_config(small(arch), d);
    c.lr = 1e-3;
    torch::manual_seed(0);
    PolicyNetwork net(c);
    auto opt = make_optimizer(net, c);
    WindowSampler s(d, c.context, 0);
    const int steps = arch == "bc" ? 600 : 150;  // the small MLP learns slower per step (and steps in microseconds)
    const auto [first, last] = first_and_last_loss(net, *opt, net.sample(s), steps);
    EXPECT_LT(last, 0.1 * first) << arch << ": " << first << " -> " << last;
  }
}

TEST_F(PolicyTraining, ResumeIsBitIdenticalToAnUninterruptedRun) {
  Scratch s("resume");
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  for (const std::string arch : {"cotpc", "bc"}) {
    const std::string full = s / (arch + "_full"), cut = s / (arch + "_cut");
    train_policy(d, options(arch, full));
    train_policy(d, options(arch, cut));
    // As if killed after checkpoint 8: its later checkpoint is gone and latest.json is step 8's.
    fs::remove(fs::path(cut) / checkpoint_weights_name(12));
    fs::remove(fs::path(cut) / "checkpoint_000012.json");
    fs::copy_file(fs::path(cut) / "checkpoint_000008.json", fs::path(cut) / "latest.json",
                  fs::copy_options::overwrite_existing);
    const auto r = train_policy(d, options(arch, cut));
    EXPECT_EQ(r.start_step, 8);
    auto a = load_policy(full), b = load_policy(cut);
    EXPECT_EQ(b.meta.at("step"), 12);
    expect_same_weights(*a.net, *b.net);
    // A complete run resumed does nothing more.
    EXPECT_EQ(train_policy(d, options(arch, cut)).start_step, 12);
  }
}

// Not only the weights: a resumed run writes the files of an uninterrupted
// one, byte for byte (the checkpoints' metadata but for the wall-clock
// "seconds"): the losses of the last 100 steps behind the history's means
// are saved with each checkpoint, and the optimiser's state is written by
// position, not by tensor address (nn/training_archive.h).
TEST_F(PolicyTraining, AResumedRunWritesTheFilesOfAnUninterruptedOne) {
  Scratch s("resume_bytes");
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  const std::string full = s / "full", cut = s / "cut";
  train_policy(d, options("cotpc", full));
  train_policy(d, options("cotpc", cut));
  for (const int64_t step : {8, 12}) {  // as if killed after checkpoint 4
    fs::remove(fs::path(cut) / checkpoint_weights_name(step));
    char meta[32];
    std::snprintf(meta, sizeof meta, "checkpoint_%06lld.json", static_cast<long long>(step));
    fs::remove(fs::path(cut) / meta);
  }
  fs::copy_file(fs::path(cut) / "checkpoint_000004.json", fs::path(cut) / "latest.json",
                fs::copy_options::overwrite_existing);
  ASSERT_EQ(train_policy(d, options("cotpc", cut)).start_step, 4);
  auto bytes = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  int compared = 0;
  for (const auto& e : fs::directory_iterator(full)) {
    const auto name = e.path().filename().string();
    const fs::path other = fs::path(cut) / name;
    ASSERT_TRUE(fs::exists(other)) << name;
    if (e.path().extension() == ".pt") {
      EXPECT_TRUE(bytes(e.path()) == bytes(other)) << name;
    } else {
      auto a = nlohmann::json::parse(bytes(e.path())), b = nlohmann::json::parse(bytes(other));
      a.erase("seconds");
      b.erase("seconds");
      EXPECT_EQ(a.dump(1), b.dump(1)) << name;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 7);  // 3 checkpoints' .pt and .json, latest.json
}

// A kill between a checkpoint's .json and latest.json leaves latest.json one
// checkpoint behind, or absent at the first: a reader (policy eval) still
// gets the newest complete checkpoint, not latest.json's.
TEST_F(PolicyTraining, AReaderUsesTheNewestCheckpointWhateverLatestJsonSays) {
  Scratch s("latest");
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  const fs::path m = s / "m";
  train_policy(d, options("cotpc", m.string()));
  const auto whole = load_policy(m.string());
  ASSERT_EQ(whole.meta.at("step"), 12);
  fs::copy_file(m / "checkpoint_000008.json", m / "latest.json", fs::copy_options::overwrite_existing);
  auto stale = load_policy(m.string());
  EXPECT_EQ(stale.meta.at("step"), 12);
  expect_same_weights(*whole.net, *stale.net);
  fs::remove(m / "latest.json");
  EXPECT_EQ(read_checkpoint_meta(m.string()).at("step"), 12);
  EXPECT_EQ(read_checkpoint_meta(m.string(), 8).at("step"), 8);
  // A checkpoint's .json renamed to another step's name is refused.
  fs::copy_file(m / "checkpoint_000008.json", m / "checkpoint_000016.json");
  try {
    read_checkpoint_meta(m.string());
    ADD_FAILURE() << "accepted";
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint_000016.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step"), std::string::npos) << e.what();
  }
}

// --threads bounds OpenBLAS's own pool too (it ran on every core before), and
// the checkpoint says what it ran at.
TEST_F(PolicyTraining, ThreadsBoundOpenBlasAndAreRecorded) {
  Scratch s("threads");
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  for (const int threads : {1, 2}) {
    auto o = options("dt", s / ("t" + std::to_string(threads)));
    o.threads = threads;
    o.config.steps = 4;
    train_policy(d, o);
    const auto meta = read_checkpoint_meta(o.out_dir);
    EXPECT_EQ(meta.at("threads"), threads);
    if (ig::nn::blas_threads() == 0) {
      EXPECT_EQ(meta.at("blas_threads"), 0);
      GTEST_SKIP() << "the BLAS LibTorch loaded is not OpenBLAS";
    }
    EXPECT_EQ(meta.at("blas_threads"), threads);
    EXPECT_EQ(ig::nn::blas_threads(), threads);
  }
}

TEST_F(PolicyTraining, ADirectoryOfAnotherRunIsAnError) {
  Scratch s("other_run");
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  train_policy(d, options("dt", s / "m"));
  auto o = options("dt", s / "m");
  o.config.lr = 1e-3;
  try {
    train_policy(d, o);
    FAIL() << "accepted";
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.config.lr"), std::string::npos) << e.what();
  }
}

TEST_F(PolicyTraining, TruncatedOrCorruptedWeightsAreOneLineErrors) {
  Scratch s("corrupt");
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  train_policy(d, options("cotpc", s / "m"));
  const std::string pt = s / ("m/" + checkpoint_weights_name(12));
  std::string bytes;
  {
    std::ifstream f(pt, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  }
  auto expect_error = [&](const std::string& what) {
    try {
      load_policy(s / "m");
      ADD_FAILURE() << "accepted";
    } catch (const ig::Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(pt), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  };
  std::ofstream(pt, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expect_error("truncated");
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x5a;
  std::ofstream(pt, std::ios::binary) << flipped;
  expect_error("corrupted");
  EXPECT_THROW(load_policy(s / "nothing"), ig::Error);
}

TEST_F(PolicyTraining, ParallelGradientsEqualTheWholeBatchsAndAreDeterministic) {
  const auto d = load_training_data(data.demos, data.keys, 500, 0);
  for (const std::string arch : {"cotpc", "bc"}) {
    const PolicyConfig c = complete_config(small(arch), d);
    torch::manual_seed(0);
    PolicyNetwork net(c);
    WindowSampler s(d, c.context, 3);
    const auto batch = net.sample(s);
    auto grads = [&](int workers) {
      const auto l = parallel_gradients(net, batch, workers);
      std::vector<torch::Tensor> g;
      for (const auto& p : net.module().parameters()) g.push_back(p.grad().clone());
      return std::make_pair(l.total.item<double>(), g);
    };
    const auto one = grads(1), two = grads(2), again = grads(2);
    EXPECT_NEAR(one.first, two.first, 1e-6 * std::abs(one.first)) << arch;
    for (size_t i = 0; i < one.second.size(); ++i) {
      EXPECT_TRUE(torch::allclose(one.second[i], two.second[i], 1e-4, 1e-7)) << arch << " parameter " << i;
      EXPECT_TRUE(torch::equal(two.second[i], again.second[i])) << arch << " parameter " << i;  // bit-identical
    }
  }
}

// Each data-parallel worker runs its ops at one OpenMP and one BLAS thread,
// even after ATen's first parallel op in that thread (which sets the
// thread's OpenMP count to the global one: every worker had a team of W).
TEST(DataParallel, WorkersStayAtOneThreadAfterATensFirstParallelOp) {
  ig::nn::set_compute_threads(2);
  std::vector<int> omp(2, 0), blas(2, 0);
  run_chunks(8, 2, [&](int w, int64_t, int64_t) {
    at::get_num_threads();  // what ATen's parallel_for does first in a thread
    omp[static_cast<size_t>(w)] = omp_get_max_threads();
    blas[static_cast<size_t>(w)] = ig::nn::blas_threads();
  });
  EXPECT_EQ(omp, (std::vector<int>{1, 1}));
  if (ig::nn::blas_threads() != 0) {
    EXPECT_EQ(blas, (std::vector<int>{1, 1}));
    EXPECT_EQ(ig::nn::blas_threads(), 2);  // restored after the workers
  }
  EXPECT_THROW(run_chunks(4, 2, [&](int w, int64_t, int64_t) { if (w == 1) throw std::runtime_error("worker"); }),
               std::runtime_error);
}
