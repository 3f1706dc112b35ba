// Length normalisation against hand-computed values (numpy.interp and
// numpy.pad(mode="reflect") give the same numbers; see comments).
#include <gtest/gtest.h>

#include "core/error.h"
#include "data/length_normalize.h"

using ig::Array;
using ig::LengthStrategy;

namespace {

Array<float> column(std::vector<float> v) {
  Array<float> a({static_cast<int64_t>(v.size()), 1});
  a.data = std::move(v);
  return a;
}

void expect_rows(const Array<float>& a, std::vector<float> want) {
  ASSERT_EQ(a.shape, (std::vector<int64_t>{static_cast<int64_t>(want.size()), 1}));
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(a.data[i], want[i], 1e-5) << "row " << i;
}

}  // namespace

TEST(LengthNormalize, InterpolateKeepsEndsAndInterpolatesBetween) {
  // Positions j*(n-1)/(L-1): L=3 of n=5 samples rows 0, 2, 4.
  expect_rows(ig::resample_linear(column({0, 10, 0, 10, 0}), 3), {0, 0, 0});
  // L=4: positions 0, 4/3, 8/3, 4 -> 10*(2/3), 10*(2/3) (np.interp agrees).
  expect_rows(ig::resample_linear(column({0, 10, 0, 10, 0}), 4), {0, 20.f / 3, 20.f / 3, 0});
  // Upsampling two rows to five.
  expect_rows(ig::resample_linear(column({1, 3}), 5), {1, 1.5, 2, 2.5, 3});
  // Same length: unchanged; one row in: constant; one row out: the first.
  expect_rows(ig::resample_linear(column({4, -1, 2}), 3), {4, -1, 2});
  expect_rows(ig::resample_linear(column({5}), 3), {5, 5, 5});
  expect_rows(ig::resample_linear(column({5, 6, 7}), 1), {5});
}

TEST(LengthNormalize, InterpolateTreatsColumnsIndependently) {
  Array<float> a({3, 2});
  a.data = {0, 100, 1, 200, 2, 400};
  Array<float> b = ig::resample_linear(a, 5);
  ASSERT_EQ(b.shape, (std::vector<int64_t>{5, 2}));
  const std::vector<float> want = {0, 100, 0.5, 150, 1, 200, 1.5, 300, 2, 400};
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(b.data[i], want[i], 1e-4);
}

TEST(LengthNormalize, TruncateKeepsFirstRows) {
  expect_rows(ig::truncate_rows(column({0, 1, 2, 3, 4}), 3), {0, 1, 2});
  EXPECT_THROW(ig::truncate_rows(column({0, 1}), 3), ig::Error);
}

TEST(LengthNormalize, ReflectPadLikeNumpyReflect) {
  // np.pad(arange(4), (0,3), "reflect") = [0 1 2 3 2 1 0]
  expect_rows(ig::reflect_pad(column({0, 1, 2, 3}), 7), {0, 1, 2, 3, 2, 1, 0});
  // Pad longer than the sequence keeps bouncing: (0,5) -> [0 1 2 3 2 1 0 1 2]
  expect_rows(ig::reflect_pad(column({0, 1, 2, 3}), 9), {0, 1, 2, 3, 2, 1, 0, 1, 2});
  expect_rows(ig::reflect_pad(column({1, 2}), 5), {1, 2, 1, 2, 1});
  expect_rows(ig::reflect_pad(column({7}), 4), {7, 7, 7, 7});
  expect_rows(ig::reflect_pad(column({1, 2, 3}), 3), {1, 2, 3});
  EXPECT_THROW(ig::reflect_pad(column({1, 2, 3}), 2), ig::Error);
}

TEST(LengthNormalize, SetTargetsShortestOrLongest) {
  const std::vector<int64_t> lengths = {5, 3, 8};
  EXPECT_EQ(ig::target_length(LengthStrategy::Interpolate, lengths), 3);
  EXPECT_EQ(ig::target_length(LengthStrategy::Truncate, lengths), 3);
  EXPECT_EQ(ig::target_length(LengthStrategy::ReflectPad, lengths), 8);
  auto out = ig::normalize_lengths({column({0, 1, 2, 3, 4}), column({9, 8, 7})}, LengthStrategy::Interpolate);
  expect_rows(out[0], {0, 2, 4});
  expect_rows(out[1], {9, 8, 7});
  out = ig::normalize_lengths({column({0, 1, 2, 3, 4}), column({9, 8, 7})}, LengthStrategy::ReflectPad);
  expect_rows(out[1], {9, 8, 7, 8, 9});
  out = ig::normalize_lengths({column({0, 1, 2, 3, 4}), column({9, 8, 7})}, LengthStrategy::Truncate, 2);
  expect_rows(out[0], {0, 1});
  EXPECT_THROW(ig::target_length(LengthStrategy::Truncate, {}), ig::Error);
}

TEST(LengthNormalize, IndexMapsBackAndForth) {
  const auto I = LengthStrategy::Interpolate, T = LengthStrategy::Truncate, R = LengthStrategy::ReflectPad;
  // Interpolate L=3 of n=5: normalised row 1 is own row 2; soft 1.4 -> 2.8.
  EXPECT_DOUBLE_EQ(ig::to_own_index(1, 3, 5, I), 2.0);
  EXPECT_DOUBLE_EQ(ig::to_own_index(1.4, 3, 5, I), 2.8);
  EXPECT_EQ(ig::to_own_row(1.4, 3, 5, I), 3);
  EXPECT_EQ(ig::to_own_row(2, 3, 5, I), 4);
  EXPECT_DOUBLE_EQ(ig::to_normalized_index(2.8, 5, 3, I), 1.4);
  // L=51 of n=81 (a 50- and an 80-action episode): last maps to last.
  EXPECT_EQ(ig::to_own_row(50, 51, 81, I), 80);
  EXPECT_EQ(ig::to_own_row(25, 51, 81, I), 40);
  // Truncate: identity, forward clamps rows that were cut off.
  EXPECT_DOUBLE_EQ(ig::to_own_index(2, 3, 5, T), 2.0);
  EXPECT_DOUBLE_EQ(ig::to_normalized_index(4, 5, 3, T), 2.0);
  // Reflect-pad (n=4): padded rows 4, 5, 6, 7 copy own rows 2, 1, 0, 1.
  EXPECT_EQ(ig::to_own_row(4, 9, 4, R), 2);
  EXPECT_EQ(ig::to_own_row(5, 9, 4, R), 1);
  EXPECT_EQ(ig::to_own_row(6, 9, 4, R), 0);
  EXPECT_EQ(ig::to_own_row(7, 9, 4, R), 1);
  EXPECT_DOUBLE_EQ(ig::to_own_index(3.5, 9, 4, R), 2.5);
  EXPECT_DOUBLE_EQ(ig::to_normalized_index(2, 4, 9, R), 2.0);
  // Round trips of the interpolation maps.
  for (double t : {0.0, 1.0, 17.25, 80.0})
    EXPECT_NEAR(ig::to_own_index(ig::to_normalized_index(t, 81, 51, I), 51, 81, I), t, 1e-12);
}

TEST(LengthNormalize, StrategyNames) {
  for (auto s : {LengthStrategy::Interpolate, LengthStrategy::Truncate, LengthStrategy::ReflectPad})
    EXPECT_EQ(ig::parse_length_strategy(ig::length_strategy_name(s)), s);
  try {
    ig::parse_length_strategy("zero-pad", "--length");
    FAIL();
  } catch (const ig::Error& e) {
    EXPECT_STREQ(e.what(), "--length: unknown length strategy 'zero-pad' (known: interpolate, truncate, reflect-pad)");
  }
}
