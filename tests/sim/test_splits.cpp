// Splits: named, reproducible, disjoint lists of reset configurations.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>

#include "core/error.h"
#include "sim/tasks/faucet_models.h"
#include "sim/tasks/peg_geometry.h"
#include "sim/world/splits.h"
#include "core/progress.h"
#include "data/demo_file.h"
#include "sim/recording/demo_generation.h"
#include "../support/error_of.h"

using namespace ig::sim;
namespace fs = std::filesystem;

namespace {

using ig::test::error_of;
}  // namespace

TEST(Splits, EveryTaskHasSeenAndUnseenAndOnlyTurnFaucetZeroShot) {
  for (const auto& t : split_tasks()) {
    const auto names = split_names(t);
    EXPECT_EQ(names[0], "seen");
    EXPECT_EQ(names[1], "unseen");
    EXPECT_EQ(names.size(), t == "TurnFaucet" ? 3u : 2u) << t;
  }
  EXPECT_EQ(make_split("PickCube", "seen").configs.size(), 500u);
  EXPECT_EQ(make_split("PickCube", "unseen").configs.size(), 100u);
  EXPECT_EQ(make_split("PegInsertionSide", "unseen").configs.size(), 400u);
  EXPECT_EQ(make_split("TurnFaucet", "zero-shot").configs.size(), 100u);
}

TEST(Splits, SeenIsTheTrainingSeedsAndUnseenIsDisjoint) {
  for (const auto& t : split_tasks()) {
    std::set<uint64_t> seen;
    const auto s = make_split(t, "seen");
    for (size_t i = 0; i < s.configs.size(); ++i) {
      EXPECT_EQ(s.configs[i].seed, i);  // `demos generate --seed 0` uses seeds 0, 1, ...
      seen.insert(s.configs[i].seed);
    }
    // Even the largest seen split stays clear of every unseen seed.
    const auto big_seen = make_split(t, "seen", split_seed_range(t, "seen").size);
    for (const auto& name : split_names(t)) {
      if (name == "seen") continue;
      for (const auto& c : make_split(t, name, split_seed_range(t, name).size).configs)
        EXPECT_GE(c.seed, big_seen.configs.back().seed + 1) << t << " " << name;
    }
  }
}

TEST(Splits, Reproducible) {
  for (const auto& t : split_tasks())
    for (const auto& name : split_names(t)) {
      const auto a = make_split(t, name), b = make_split(t, name);
      ASSERT_EQ(a.configs.size(), b.configs.size());
      for (size_t i = 0; i < a.configs.size(); ++i) {
        EXPECT_EQ(a.configs[i].seed, b.configs[i].seed);
        EXPECT_EQ(a.configs[i].reset_kwargs, b.configs[i].reset_kwargs);
      }
      // A shorter split is a prefix of the default one.
      const auto p = make_split(t, name, 7);
      for (size_t i = 0; i < 7; ++i) EXPECT_EQ(p.configs[i].reset_kwargs, a.configs[i].reset_kwargs);
    }
}

TEST(Splits, UnseenPegSizesAreOutsideTheTrainingRangesAndBuildable) {
  const auto s = make_split("PegInsertionSide", "unseen");
  int long_pegs = 0, thick_pegs = 0;
  for (const auto& c : s.configs) {
    const double L = c.reset_kwargs.at("peg_half_length"), r = c.reset_kwargs.at("peg_radius");
    EXPECT_TRUE(L < PegTrainingRange::half_length_lo || L > PegTrainingRange::half_length_hi) << L;
    EXPECT_TRUE(r < PegTrainingRange::radius_lo || r > PegTrainingRange::radius_hi) << r;
    EXPECT_NO_THROW(validate_peg_size({L, r, 0.003}));
    long_pegs += L > PegTrainingRange::half_length_hi;
    thick_pegs += r > PegTrainingRange::radius_hi;
  }
  // Both sides of each range are used (binomial(400, 1/2): far from the edges).
  EXPECT_GT(long_pegs, 150);
  EXPECT_LT(long_pegs, 250);
  EXPECT_GT(thick_pegs, 150);
  EXPECT_LT(thick_pegs, 250);
  // The seen peg split leaves sizes to the env's own training draw.
  EXPECT_TRUE(make_split("PegInsertionSide", "seen").configs[0].reset_kwargs.empty());
}

TEST(Splits, FaucetSplitsNameTheirModels) {
  const auto train = faucet_model_ids(false), zs = faucet_model_ids(true);
  const std::set<std::string> train_set(train.begin(), train.end()), zs_set(zs.begin(), zs.end());
  std::set<std::string> used_zs;
  for (const auto& c : make_split("TurnFaucet", "zero-shot").configs) {
    const std::string id = c.reset_kwargs.at("model_id");
    EXPECT_TRUE(zs_set.count(id)) << id;
    used_zs.insert(id);
  }
  EXPECT_EQ(used_zs, zs_set);  // every held-out model is evaluated
  for (const auto& name : {"seen", "unseen"})
    for (const auto& c : make_split("TurnFaucet", name).configs) {
      const std::string id = c.reset_kwargs.at("model_id");
      EXPECT_TRUE(train_set.count(id)) << id;
      EXPECT_EQ(id, faucet_model_for_seed(c.seed));  // what a reset without model_id picks
    }
}

TEST(Splits, BadNamesAndCountsAreOneLineErrors) {
  const std::string unknown = error_of([] { make_split("PickCube", "zero-shot"); });
  EXPECT_EQ(unknown, "split: name: unknown split 'zero-shot' for PickCube (known: seen, unseen)");
  EXPECT_NE(error_of([] { make_split("PickCube", "sen"); }).find("unknown split 'sen'"), std::string::npos);
  EXPECT_NE(error_of([] { make_split("OpenDrawer", "seen"); }).find("split: task: no splits for task 'OpenDrawer'"),
            std::string::npos);
  EXPECT_NE(error_of([] { make_split("PickCube", "unseen", 0); }).find("split: count: 0"), std::string::npos);
  EXPECT_NE(error_of([] { make_split("PickCube", "unseen", 1001); }).find("holds 1..1000"), std::string::npos);
}

// `demos generate --split NAME` goes through generate_demos: real episodes
// on the split's configurations, recorded in the demo file.
TEST(Splits, GenerateDemosRunsTheSplitsConfigurations) {
  const fs::path dir = fs::temp_directory_path() / ("ig_splits_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  GenerationOptions opt;
  opt.task = "PegInsertionSide";
  opt.split = "unseen";
  opt.num = 2;
  opt.style = "direct";
  opt.out_dir = dir.string();
  ig::Progress::set_quiet(true);
  const auto res = generate_demos(opt);
  ig::DemoReader reader(res.h5_path);
  ASSERT_EQ(reader.size(), 2);
  const auto split = make_split("PegInsertionSide", "unseen", 10);
  size_t next = 0;  // kept episodes follow the split's order (failures skipped)
  for (int64_t i = 0; i < reader.size(); ++i) {
    const auto ep = reader.read(i);
    while (next < split.configs.size() && split.configs[next].seed != static_cast<uint64_t>(ep.episode_seed)) ++next;
    ASSERT_LT(next, split.configs.size()) << "episode seed " << ep.episode_seed << " is not in the split";
    EXPECT_EQ(ep.reset_kwargs.at("peg_half_length"), split.configs[next].reset_kwargs.at("peg_half_length"));
    EXPECT_EQ(ep.reset_kwargs.at("peg_radius"), split.configs[next].reset_kwargs.at("peg_radius"));
    // The observation's peg half-size is the split's size, not a training draw.
    EXPECT_FLOAT_EQ(ep.obs.at(0, 39), static_cast<float>(split.configs[next].reset_kwargs.at("peg_half_length").get<double>()));
  }
  EXPECT_EQ(reader.meta().at("generation").at("split"), "unseen");
  // Unknown split names fail before any work, leaving no file.
  opt.split = "zero-shot";
  opt.out_dir = (dir / "bad").string();
  EXPECT_THROW(generate_demos(opt), ig::Error);
  EXPECT_FALSE(fs::exists(dir / "bad" / fs::path(res.h5_path).filename()));
  fs::remove_all(dir);
}
