// The self-consistency choice, against scores worked out by hand.
#include <gtest/gtest.h>

#include "concepts/self_consistency.h"

using ig::most_consistent;

TEST(SelfConsistency, ContentWordsDropFillerAndPossessives) {
  EXPECT_EQ(ig::content_words("The robotic arm's gripper IS aligned, with the cube."),
            (std::set<std::string>{"robotic", "arm", "gripper", "aligned", "with", "cube"}));
  EXPECT_DOUBLE_EQ(ig::jaccard_similarity("Cube on the plate.", "the cube is ON a plate"), 1.0);
  EXPECT_DOUBLE_EQ(ig::jaccard_similarity("Cube grasped.", "Cube held."), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(ig::jaccard_similarity("the", "a"), 1.0);  // nothing to compare: no disagreement
}

TEST(SelfConsistency, HandWorkedExample) {
  // A and B share step 1 and half-share step 2; C shares only "held" with B.
  //   J(A,B) = (1 + 1/3)/2 = 2/3,  J(A,C) = 0,  J(B,C) = (0 + 1/3)/2 = 1/6
  //   scores: A = (2/3 + 0)/2 = 1/3, B = (2/3 + 1/6)/2 = 5/12, C = (0 + 1/6)/2 = 1/12
  const std::vector<std::vector<std::string>> samples = {
      {"Arm above cube.", "Cube grasped."},
      {"Arm above the cube.", "Cube held."},
      {"Gripper over block.", "Block held."},
  };
  const auto c = most_consistent(samples);
  ASSERT_EQ(c.scores.size(), 3u);
  EXPECT_NEAR(c.scores[0], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.scores[1], 5.0 / 12.0, 1e-12);
  EXPECT_NEAR(c.scores[2], 1.0 / 12.0, 1e-12);
  EXPECT_EQ(c.chosen, 1);
}

TEST(SelfConsistency, OutlierIsNotChosenAndTiesGoToTheEarliest) {
  const std::vector<std::string> typical = {"Gripper above the peg.", "Peg grasped.", "Peg tip at the hole."};
  const std::vector<std::string> odd = {"Robot thinking about the task.", "Planning a path.", "Done."};
  // The odd one first: it must lose to the two identical typical ones, which
  // tie; the earlier of them wins.
  const auto c = most_consistent({odd, typical, typical});
  EXPECT_EQ(c.chosen, 1);
  EXPECT_DOUBLE_EQ(c.scores[1], c.scores[2]);
  EXPECT_LT(c.scores[0], c.scores[1]);
}

TEST(SelfConsistency, OneSampleScoresOne) {
  const auto c = most_consistent({{"Cube grasped."}});
  EXPECT_EQ(c.chosen, 0);
  EXPECT_EQ(c.scores, std::vector<double>{1.0});
}

TEST(SelfConsistency, RejectsRaggedSamples) {
  EXPECT_THROW(most_consistent({{"a", "b"}, {"a"}}), std::invalid_argument);
  EXPECT_THROW(most_consistent({}), std::invalid_argument);
}
