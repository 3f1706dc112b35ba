// The chance levels `clip eval` prints beside its retrieval rates, against
// hand-computed values.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "clip/training/caption_retrieval.h"

namespace {

using ig::clip::same_facts_chance;

TEST(CaptionRetrieval, SameFactsChanceIsTheMeanHypergeometricHitRate) {
  // facts a a b c: for top-1 the queries hit with 2/4, 2/4, 1/4, 1/4
  const std::vector<std::string> f = {"a", "a", "b", "c"};
  EXPECT_DOUBLE_EQ(same_facts_chance(f, 1), 0.375);
  // top-2: a misses only when both picks avoid the two a's: 1 - C(2,2)/C(4,2) = 5/6;
  // b and c: 1 - C(3,2)/C(4,2) = 1/2; mean (5/6 + 5/6 + 1/2 + 1/2) / 4 = 2/3
  EXPECT_NEAR(same_facts_chance(f, 2), 2.0 / 3.0, 1e-12);
  // k at or above the pool size always hits
  EXPECT_DOUBLE_EQ(same_facts_chance(f, 4), 1.0);
  EXPECT_DOUBLE_EQ(same_facts_chance(f, 5), 1.0);
  // all facts distinct: the exact-pair chance k / n
  const std::vector<std::string> d = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"};
  EXPECT_NEAR(same_facts_chance(d, 1), 0.1, 1e-12);
  EXPECT_NEAR(same_facts_chance(d, 5), 0.5, 1e-12);
  // all facts equal: every pick hits
  EXPECT_DOUBLE_EQ(same_facts_chance(std::vector<std::string>(7, "x"), 1), 1.0);
  EXPECT_DOUBLE_EQ(same_facts_chance({}, 5), 0.0);
}

}  // namespace
