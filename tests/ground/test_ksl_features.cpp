// KSL-Net inputs: standardisation then length normalisation (A.4, via
// data/length_normalize.h), f^c rescaling, concept embeddings, and clear
// errors on bad inputs; hand-computed values.
#include <gtest/gtest.h>

#include "core/error.h"
#include "ground/trajectory_features.h"
#include "../support/error_of.h"

using namespace ig::ground;

namespace {

using ig::test::error_of;
ig::Array<float> rows(std::vector<float> v, int64_t D) {
  ig::Array<float> a({static_cast<int64_t>(v.size()) / D, D});
  a.data = std::move(v);
  return a;
}
}  // namespace

TEST(KslFeatures, StandardisedResampledAndRescaled) {
  RawGroundingInputs raw;
  raw.obs = {rows({0, 5, 2, 5, 4, 5}, 2), rows({6, 5, 8, 5, 10, 5, 12, 5, 14, 5}, 2)};  // dim 1 constant
  raw.fc = {rows({1, 2, 1}, 3), rows({0, 1, 2, 1, 0}, 5)};  // K = 1
  auto tf = build_trajectory_features(raw, ig::LengthStrategy::Interpolate);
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
  auto tf = build_trajectory_features(raw, ig::LengthStrategy::Interpolate);
  EXPECT_EQ(tf.features.size(2), 3);  // 1 obs dim + 2 embedding dims
  EXPECT_EQ(tf.states.size(2), 1);
  EXPECT_FALSE(tf.one_hot_concepts);
  // unit RMS: every entry has |0.5| -> 1.
  EXPECT_NEAR(tf.concepts[1][0].item<float>(), -1.0f, 1e-6);
}

TEST(KslFeatures, ClearErrors) {
  RawGroundingInputs raw;
  EXPECT_NE(error_of([&] { build_trajectory_features(raw, ig::LengthStrategy::Interpolate, "d.h5"); }).find("no trajectories"),
            std::string::npos);
  raw.obs = {rows({0, 1}, 1)};
  raw.fc = {rows({1, 1, 1, 1, 1, 1}, 2)};  // K = 3 concepts, 2 frames
  auto e = error_of([&] { build_trajectory_features(raw, ig::LengthStrategy::Interpolate, "s.h5"); });
  EXPECT_NE(e.find("fewer than the K = 3"), std::string::npos) << e;
  raw.fc = {rows({1, 1}, 2)};
  raw.fc[0].data[1] = std::numeric_limits<float>::quiet_NaN();
  e = error_of([&] { build_trajectory_features(raw, ig::LengthStrategy::Interpolate, "s.h5"); });
  EXPECT_NE(e.find("s.h5: trajectory 0 fc: contains NaN"), std::string::npos) << e;
  raw.fc = {rows({1, 1, 1}, 3)};  // 3 frames for a 2-frame trajectory
  e = error_of([&] { build_trajectory_features(raw, ig::LengthStrategy::Interpolate, "s.h5"); });
  EXPECT_NE(e.find("trajectory 0 fc: expected [1, 2]"), std::string::npos) << e;
}
