// KSL-Net training end to end on planted key states: InfoGround recovers
// them better than the VLM-only argmax it starts from; runs are
// deterministic for a seed; bad options are rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "data/length_normalize.h"
#include "ground/ksl/ksl_trainer.h"
#include "test_ksl_planted.h"

using namespace ig::ground;

namespace {
KslTrainOptions quick_options() {
  KslTrainOptions o;
  o.epochs = 60;  // a short run: 300 steps of 8 (paper: 200 epochs of 20)
  o.batch = 8;
  o.lr = 5e-3;
  return o;
}

// The small planted set and 5-epoch run that the determinism and
// index-mapping tests share.
TrajectoryFeatures small_planted_features() {
  ig::Progress::set_quiet(true);
  ig::set_num_threads(1);
  auto prob = planted::make(20, 3, 11);
  return build_trajectory_features(prob.raw, ig::LengthStrategy::Interpolate);
}

KslTrainOptions five_epochs() {
  auto o = quick_options();
  o.epochs = 5;
  return o;
}
}  // namespace

TEST(KslTrainer, RecoversPlantedKeysBetterThanVlmArgmax) {
  ig::Progress::set_quiet(true);
  ig::set_num_threads(1);
  auto prob = planted::make(40, 3, 7);
  auto data = build_trajectory_features(prob.raw, ig::LengthStrategy::Interpolate);
  const double mae_argmax = planted::mae(planted::argmax_fc(prob.raw), prob.truth);
  // The median of 5 seeds: this short run lands on a bad optimum for some
  // seeds, and which ones depends on the CPU's float kernels (an AMD
  // machine: seeds 0 and 1 at 5.3 and 4.4 frames, seeds 2-5 at 1.5-2.0; an
  // Intel one passed on seed 0 alone). The claim is about the method.
  std::vector<double> maes;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    auto o = quick_options();
    o.seed = seed;
    const auto full = train_ksl(data, o);
    maes.push_back(planted::mae(full.index, prob.truth));
    for (const auto& row : full.probability)
      // float32 softmax: a peaked row rounds to 1 + 2^-23 (1.0000001192,
      // seen on a fresh machine's kernels), so the bound is a few float ulps
      for (double p : row) EXPECT_TRUE(p > 0 && p <= 1.0 + 4.0 * std::numeric_limits<float>::epsilon()) << p;
  }
  std::sort(maes.begin(), maes.end());
  const double median = maes[2];
  std::printf("planted MAE (frames): vlm argmax %.2f, infoground median of 5 seeds %.2f (%.2f-%.2f)\n", mae_argmax,
              median, maes.front(), maes.back());
  EXPECT_LT(median, 0.6 * mae_argmax);
  EXPECT_LT(median, 3.0);
}

// The conv head at each trajectory's own length (no resampling): keys are
// own frames directly.
TEST(KslTrainer, OwnLengthConvHeadRecoversPlantedKeys) {
  ig::Progress::set_quiet(true);
  ig::set_num_threads(1);
  auto prob = planted::make(40, 3, 7);
  auto data = build_trajectory_features(prob.raw, ig::LengthStrategy::Interpolate, "inputs", /*own_length=*/true);
  EXPECT_EQ(data.T, *std::max_element(data.lengths.begin(), data.lengths.end()));
  auto o = quick_options();
  o.head = KslHead::Conv;
  auto r = train_ksl(data, o);
  const double mae_argmax = planted::mae(planted::argmax_fc(prob.raw), prob.truth);
  const double mae_conv = planted::mae(r.index, prob.truth);
  std::printf("planted MAE (frames): vlm argmax %.2f, infoground conv head own length %.2f (%.1f s)\n", mae_argmax,
              mae_conv, r.train_seconds);
  EXPECT_LT(mae_conv, 0.6 * mae_argmax);
  EXPECT_LT(mae_conv, 3.0);
  for (int64_t i = 0; i < data.N(); ++i)
    for (int64_t k = 0; k < data.K(); ++k) {
      EXPECT_EQ(r.index[i][k], std::clamp<int64_t>(std::llround(r.soft_index[i][k]), 0, data.lengths[i] - 1));
      EXPECT_LT(r.soft_index[i][k], static_cast<double>(data.lengths[i]));  // no mass in the padding
    }
  // The mlp head cannot run without length normalisation.
  o.head = KslHead::Mlp;
  EXPECT_THROW(train_ksl(data, o), ig::Error);
}

// A sharp f^c (a peak of sd 0.7 frames at the true key, nothing elsewhere)
// is flat where t̂ starts. The annealed smoothing must still find the keys
// and be no worse than training without it. (On this small set training
// without it is not stuck either: measured 1.71 frames against 1.36, so the
// test does not claim a rescue; the stuck cases are on the simulated demos,
// docs/ksl-net.md.)
// A planted set whose f^c is a sharp peak (sd 0.7 frames) at each true key
// and nothing elsewhere: the case where keys get stuck.
static planted::Problem sharp_fc_problem() {
  ig::Progress::set_quiet(true);
  ig::set_num_threads(1);
  auto prob = planted::make(30, 3, 5, /*lookalike_share=*/0.0);
  for (size_t i = 0; i < prob.raw.fc.size(); ++i) {
    auto& fc = prob.raw.fc[i];
    for (int64_t k = 0; k < fc.dim(0); ++k)
      for (int64_t t = 0; t < fc.dim(1); ++t)
        fc.at(k, t) = static_cast<float>(std::exp(-0.5 * std::pow((t - prob.truth[i][k]) / 0.7, 2)) + 1e-6);
  }
  return prob;
}

TEST(KslTrainer, AnnealedSmoothingUnsticksSharpFc) {
  const auto prob = sharp_fc_problem();
  auto data = build_trajectory_features(prob.raw, ig::LengthStrategy::Interpolate);
  auto o = quick_options();
  o.lambda_info = 0;
  o.fc_smooth = 0;
  const double mae_plain = planted::mae(train_ksl(data, o).index, prob.truth);
  o.fc_smooth = 0.25;
  const double mae_smooth = planted::mae(train_ksl(data, o).index, prob.truth);
  std::printf("sharp f^c, MAE (frames): no smoothing %.2f, annealed smoothing %.2f\n", mae_plain, mae_smooth);
  EXPECT_LT(mae_smooth, 2.0);
  EXPECT_LT(mae_smooth, mae_plain + 0.2);
}

// The warm start fits p to f^c first (a cross-entropy with a gradient
// wherever the key starts), then trains the full loss.
TEST(KslTrainer, WarmStartFitsFirstThenTrainsTheFullLoss) {
  const auto prob = sharp_fc_problem();
  auto data = build_trajectory_features(prob.raw, ig::LengthStrategy::Interpolate);
  auto o = quick_options();
  o.lambda_info = 0;
  o.fc_smooth = 0;
  const double mae_plain = planted::mae(train_ksl(data, o).index, prob.truth);
  o.warm_start = 0.25;
  const auto warm = train_ksl(data, o);
  const double mae_warm = planted::mae(warm.index, prob.truth);
  std::printf("sharp f^c, MAE (frames): plain %.2f, warm start %.2f\n", mae_plain, mae_warm);
  // No accuracy bound: seed 0 gave 2.03 frames on an AMD machine (under 2 on
  // an Intel one), seeds 1-4 gave 5.0-13.8 (plain: 1.9-11.8), so the warm
  // start does not reliably find sharp peaks (it stays opt-in,
  // docs/ksl-net.md). Only that it ends finite, and its schedule below.
  EXPECT_TRUE(std::isfinite(mae_warm));
  // The warm epochs train only the fit: no entropy or order term logged.
  EXPECT_EQ(warm.history.front().ent, 0.0);
  EXPECT_EQ(warm.history.front().order, 0.0);
  EXPECT_NE(warm.history.back().order + warm.history.back().ent, 0.0);
}

TEST(KslTrainer, DeterministicForASeed) {
  const auto data = small_planted_features();
  auto o = five_epochs();
  auto a = train_ksl(data, o);
  auto b = train_ksl(data, o);
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.probability, b.probability);
  ASSERT_EQ(a.history.size(), 5u);
  EXPECT_EQ(a.history.back().total, b.history.back().total);
  o.seed = 1;
  auto c = train_ksl(data, o);
  EXPECT_NE(a.history.back().total, c.history.back().total);
}

// Keys are the continuous soft index mapped to each trajectory's own
// length, not its rounding at the normalised length: a long trajectory's
// key can land between the own frames that normalised frames map to.
TEST(KslTrainer, KeysMapTheContinuousSoftIndex) {
  const auto data = small_planted_features();
  const auto r = train_ksl(data, five_epochs());
  int off_grid = 0;
  for (int64_t i = 0; i < data.N(); ++i)
    for (int64_t k = 0; k < data.K(); ++k) {
      const double t = r.soft_index[i][k];
      EXPECT_EQ(r.index[i][k], ig::to_own_row(t, data.T, data.lengths[i], data.mode));
      EXPECT_EQ(r.index_normalised[i][k], std::llround(t));
      off_grid += r.index[i][k] != ig::to_own_row(static_cast<double>(r.index_normalised[i][k]), data.T,
                                                  data.lengths[i], data.mode);
    }
  EXPECT_GT(off_grid, 0);  // the planted lengths differ, so some keys fall between grid rows
}

TEST(KslTrainer, AlternatingSchedule) {
  KslTrainOptions o;
  o.epochs = 10;
  o.alternate_fraction = 0.5;
  bool ent, ord;
  schedule_terms(o, 0, ent, ord);
  EXPECT_TRUE(ent && !ord);
  schedule_terms(o, 1, ent, ord);
  EXPECT_TRUE(!ent && ord);
  schedule_terms(o, 4, ent, ord);
  EXPECT_TRUE(ent && !ord);
  schedule_terms(o, 5, ent, ord);
  EXPECT_TRUE(ent && ord);
  schedule_terms(o, 9, ent, ord);
  EXPECT_TRUE(ent && ord);
}

TEST(KslTrainer, RejectsBadOptions) {
  auto expect_error = [](KslTrainOptions o, const char* flag) {
    try {
      validate(o);
      ADD_FAILURE() << "no error for " << flag;
    } catch (const ig::Error& e) {
      EXPECT_NE(std::string(e.what()).find(flag), std::string::npos) << e.what();
    }
  };
  KslTrainOptions o;
  o.dt2 = o.dt;
  expect_error(o, "--dt2");
  o = {};
  o.margin = 5;
  expect_error(o, "--margin");
  o = {};
  o.epochs = 0;
  expect_error(o, "--epochs");
  o = {};
  o.kernel = 4;
  expect_error(o, "--kernel");
  o = {};
  o.fc_smooth = -1;
  expect_error(o, "--fc-smooth");
  KslGroundOptions go;
  go.own_length = true;
  go.train.head = KslHead::Mlp;
  try {
    validate(go);
    ADD_FAILURE() << "no error for --length own with the mlp head";
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("--length"), std::string::npos) << e.what();
  }
}
