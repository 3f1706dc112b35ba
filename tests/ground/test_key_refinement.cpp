// The refinement of interpolated KSL-Net keys inside their normalised frame's
// span (ground/ksl/key_refinement.h), on hand-made f^c rows.
#include <gtest/gtest.h>

#include <vector>

#include "data/array.h"
#include "ground/ksl/key_refinement.h"

namespace {

using ig::Array;
using ig::ground::refine_keys_in_cell;
using ig::ground::refinement_half_width;

Array<float> rows(const std::vector<std::vector<float>>& r) {
  Array<float> a({static_cast<int64_t>(r.size()), static_cast<int64_t>(r[0].size())});
  for (size_t k = 0; k < r.size(); ++k)
    for (size_t t = 0; t < r[k].size(); ++t) a.at(static_cast<int64_t>(k), static_cast<int64_t>(t)) = r[k][t];
  return a;
}

TEST(KeyRefinement, HalfWidthIsHalfTheSpanOfANormalisedFrameRoundedUp) {
  // T = 11: a 41-frame trajectory has 4 own frames per normalised frame
  EXPECT_EQ(refinement_half_width(41, 11), 2);
  EXPECT_EQ(refinement_half_width(31, 11), 2);  // span 3 -> 1.5 -> 2
  EXPECT_EQ(refinement_half_width(21, 11), 1);  // span 2
  EXPECT_EQ(refinement_half_width(11, 11), 0);  // the shortest: nothing hidden
  EXPECT_EQ(refinement_half_width(12, 11), 1);  // span 1.1 -> 0.55 -> 1
  EXPECT_EQ(refinement_half_width(50, 1), 0);
}

TEST(KeyRefinement, KeysMoveToTheFcPeakWithinTheSpanAndNoFurther) {
  // trajectory 0: 21 frames at T = 11, half-width 1
  //   concept 0: peak at 6, key 5 -> 6
  //   concept 1: a higher peak at 15, key 12: outside 11..13, so the best inside (11) wins
  //   concept 2: flat: the key 17 stays
  std::vector<float> c0(21, 0.1f), c1(21, 0.1f), c2(21, 1.0f);
  c0[6] = 2.0f;
  c1[15] = 5.0f;
  c1[11] = 0.3f;
  // trajectory 1: the shortest (11 frames): never moves
  std::vector<float> d0(11, 0.1f);
  d0[4] = 3.0f;
  const auto out = refine_keys_in_cell({rows({c0, c1, c2}), rows({d0})}, {{5, 12, 17}, {3}}, 11);
  EXPECT_EQ(out[0], (std::vector<int64_t>{6, 11, 17}));
  EXPECT_EQ(out[1], (std::vector<int64_t>{3}));
}

TEST(KeyRefinement, EqualPeaksGoToTheEarliestAndKeysAtTheEdgesStayInside) {
  std::vector<float> a(41, 0.0f), b(41, 0.0f);
  a[1] = a[3] = 1.0f;  // key 2, half-width 2: 1 and 3 tie, the earliest wins
  b[40] = 1.0f;        // key 39 near the end: the window is clipped at 40
  const auto out = refine_keys_in_cell({rows({a, b})}, {{2, 39}}, 11);
  EXPECT_EQ(out[0], (std::vector<int64_t>{1, 40}));
}

TEST(KeyRefinement, KeysInOrderStayInOrder) {
  // 41 frames at T = 11, half-width 2; keys 10 and 11 (in order).
  //   concept 0: its peak at 12 is past concept 1's key 11, so its window
  //   is 8..11, where 11 (0.5) is the best -> 11
  //   concept 1: its peak at 9 is before concept 0's refined key 11, so
  //   its window is 11..13, all 0 -> stays 11
  // Each moved alone they would swap (12, 9).
  std::vector<float> a(41, 0.0f), b(41, 0.0f);
  a[12] = 1.0f;
  a[11] = 0.5f;
  b[9] = 1.0f;
  EXPECT_EQ(refine_keys_in_cell({rows({a, b})}, {{10, 11}}, 11)[0], (std::vector<int64_t>{11, 11}));
  // keys already out of order (12, then 10) move apart no further: concept
  // 0 not above 12 (its peak at 13), concept 1 not below 10 (its peak at 9);
  // towards each other they may (concept 1's 0.5 at 11 -> 11)
  std::vector<float> c(41, 0.0f), d(41, 0.0f);
  c[13] = 1.0f;
  d[9] = 1.0f;
  d[11] = 0.5f;
  EXPECT_EQ(refine_keys_in_cell({rows({c, d})}, {{12, 10}}, 11)[0], (std::vector<int64_t>{12, 11}));
}

TEST(KeyRefinement, MismatchedInputsAreAnError) {
  std::vector<float> a(21, 0.0f);
  EXPECT_THROW(refine_keys_in_cell({rows({a})}, {}, 11), std::exception);
  EXPECT_THROW(refine_keys_in_cell({rows({a})}, {{1, 2}}, 11), std::exception);
}

}  // namespace
