// KSL-Net inputs: length normalisation (A.4) with hand-computed values,
// index mapping back to own lengths, standardisation, f^c rescaling,
// concept embeddings, and clear errors on bad inputs.
#include <gtest/gtest.h>

#include "core/error.h"
#include "ground/trajectory_features.h"

using namespace ig::ground;

namespace {
ig::Array<float> rows(std::vector<float> v, int64_t D) {
  ig::Array<float> a({static_cast<int64_t>(v.size()) / D, D});
  a.data = std::move(v);
  return a;
}
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const ig::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(KslFeatures, ResampleModes) {
  const std::vector<float> x = {0, 10, 20, 30, 40};  // 5 frames, 1 dim
  auto up = resample_rows(x.data(), 5, 1, 3, LengthMode::Interpolate);
  EXPECT_EQ(up, (std::vector<float>{0, 20, 40}));
  auto tr = resample_rows(x.data(), 5, 1, 3, LengthMode::Truncate);
  EXPECT_EQ(tr, (std::vector<float>{0, 10, 20}));
  // numpy.pad([0,10,20], (0,5), 'reflect') = 0 10 20 10 0 10 20 10
  const std::vector<float> s = {0, 10, 20};
  auto pd = resample_rows(s.data(), 3, 1, 8, LengthMode::Pad);
  EXPECT_EQ(pd, (std::vector<float>{0, 10, 20, 10, 0, 10, 20, 10}));
  // Interpolating 3 frames to 5: half steps.
  auto fine = resample_rows(s.data(), 3, 1, 5, LengthMode::Interpolate);
  EXPECT_EQ(fine, (std::vector<float>{0, 5, 10, 15, 20}));
}

TEST(KslFeatures, IndexMapping) {
  EXPECT_EQ(normalised_length({7, 5, 9}, LengthMode::Interpolate), 5);
  EXPECT_EQ(normalised_length({7, 5, 9}, LengthMode::Pad), 9);
  // T = 5 -> L = 9: j * 8 / 4 = 2j.
  EXPECT_EQ(index_to_own_length(3, 5, 9, LengthMode::Interpolate), 6);
  EXPECT_EQ(index_to_own_length(4, 5, 9, LengthMode::Interpolate), 8);
  // T = 5 -> L = 7: 3 * 6 / 4 = 4.5 rounds away from zero to 5.
  EXPECT_EQ(index_to_own_length(3, 5, 7, LengthMode::Interpolate), 5);
  EXPECT_EQ(index_to_own_length(3, 5, 9, LengthMode::Truncate), 3);
  // Reflect-padded frame 4 of a 3-frame trajectory is frame 0.
  EXPECT_EQ(index_to_own_length(4, 8, 3, LengthMode::Pad), 0);
  EXPECT_EQ(index_to_own_length(2, 8, 3, LengthMode::Pad), 2);
}

TEST(KslFeatures, StandardisedResampledAndRescaled) {
  RawGroundingInputs raw;
  raw.obs = {rows({0, 5, 2, 5, 4, 5}, 2), rows({6, 5, 8, 5, 10, 5, 12, 5, 14, 5}, 2)};  // dim 1 constant
  raw.fc = {rows({1, 2, 1}, 3), rows({0, 1, 2, 1, 0}, 5)};  // K = 1
  auto tf = build_trajectory_features(raw, LengthMode::Interpolate);
  ASSERT_EQ(tf.T, 3);
  EXPECT_EQ(tf.lengths, (std::vector<int64_t>{3, 5}));
  ASSERT_EQ(tf.states.sizes(), (std::vector<int64_t>{2, 3, 2}));
  // dim 0 over all 8 frames: 0 2 4 6 8 10 12 14 -> mean 7, std sqrt(21).
  const double sd = std::sqrt(21.0);
  EXPECT_NEAR(tf.states[0][0][0].item<float>(), (0 - 7) / sd, 1e-5);
  EXPECT_NEAR(tf.states[1][1][0].item<float>(), (10 - 7) / sd, 1e-5);  // frame 2 of 5
  EXPECT_NEAR(tf.states[1][2][1].item<float>(), 0.0, 1e-6);            // constant dim -> 0
  // f^c rows rescaled to mean 1: [1,2,1] -> *3/4; [0,1,2,1,0] at 0,2,4 -> [0,2,0] -> *3/2.
  EXPECT_NEAR(tf.fc[0][0][1].item<float>(), 1.5f, 1e-6);
  EXPECT_NEAR(tf.fc[1][0][1].item<float>(), 3.0f, 1e-6);
  EXPECT_TRUE(tf.one_hot_concepts);
  EXPECT_TRUE(torch::equal(tf.concepts, torch::eye(1)));
  EXPECT_TRUE(torch::equal(tf.features, tf.states));
}

TEST(KslFeatures, ImageAndTextEmbeddings) {
  RawGroundingInputs raw;
  raw.obs = {rows({0, 1, 2}, 1), rows({3, 4, 5}, 1)};
  raw.fc = {rows({1, 1, 1, 2, 2, 2}, 3), rows({1, 1, 1, 2, 2, 2}, 3)};  // K = 2
  raw.image_embeddings = {rows({1, 0, 1, 0, 1, 0}, 2), rows({0, 1, 0, 1, 0, 1}, 2)};
  raw.concept_embeddings = rows({0.5f, 0.5f, -0.5f, 0.5f}, 2);
  auto tf = build_trajectory_features(raw, LengthMode::Interpolate);
  EXPECT_EQ(tf.features.size(2), 3);  // 1 obs dim + 2 embedding dims
  EXPECT_EQ(tf.states.size(2), 1);
  EXPECT_FALSE(tf.one_hot_concepts);
  // unit RMS: every entry has |0.5| -> 1.
  EXPECT_NEAR(tf.concepts[1][0].item<float>(), -1.0f, 1e-6);
}

TEST(KslFeatures, ClearErrors) {
  RawGroundingInputs raw;
  EXPECT_NE(error_of([&] { build_trajectory_features(raw, LengthMode::Interpolate, "d.h5"); }).find("no trajectories"),
            std::string::npos);
  raw.obs = {rows({0, 1}, 1)};
  raw.fc = {rows({1, 1, 1, 1, 1, 1}, 2)};  // K = 3 concepts, 2 frames
  auto e = error_of([&] { build_trajectory_features(raw, LengthMode::Interpolate, "s.h5"); });
  EXPECT_NE(e.find("fewer than the K = 3"), std::string::npos) << e;
  raw.fc = {rows({1, 1}, 2)};
  raw.fc[0].data[1] = std::numeric_limits<float>::quiet_NaN();
  e = error_of([&] { build_trajectory_features(raw, LengthMode::Interpolate, "s.h5"); });
  EXPECT_NE(e.find("s.h5: trajectory 0 fc: contains NaN"), std::string::npos) << e;
  raw.fc = {rows({1, 1, 1}, 3)};  // 3 frames for a 2-frame trajectory
  e = error_of([&] { build_trajectory_features(raw, LengthMode::Interpolate, "s.h5"); });
  EXPECT_NE(e.find("trajectory 0 fc: expected [1, 2]"), std::string::npos) << e;
  EXPECT_NE(error_of([] { parse_length_mode("stretch"); }).find("--length"), std::string::npos);
}
