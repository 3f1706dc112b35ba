// The stuck-concept check: keys that sit where f^c is nearly zero.
#include <gtest/gtest.h>

#include "ground/ksl/off_peak_keys.h"

using namespace ig::ground;

TEST(OffPeakKeys, CountsKeysBelowATenthOfThePeak) {
  // 2 trajectories, 2 concepts, 4 frames. Concept 0 peaks at frame 1 in both,
  // concept 1 at frame 3.
  auto fc = torch::tensor({0.1f, 3.0f, 0.5f, 0.4f, 0.0f, 0.2f, 0.3f, 3.5f,  //
                           0.2f, 3.6f, 0.1f, 0.1f, 0.1f, 0.1f, 0.2f, 3.6f})
                .reshape({2, 2, 4});
  // Trajectory 0: concept 0 on its peak, concept 1 at frame 0 (0.0 < 0.35).
  // Trajectory 1: concept 0 at frame 2 (0.1 < 0.36), concept 1 at frame 2
  // (0.2 < 0.36).
  const auto s = off_peak_share(fc, {{1, 0}, {2, 2}});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0], 0.5);
  EXPECT_DOUBLE_EQ(s[1], 1.0);
  // A looser threshold: 0.5 of the peak of trajectory 0, concept 0 is 1.5,
  // and frame 1 (3.0) is above it; everything else stays below.
  EXPECT_DOUBLE_EQ(off_peak_share(fc, {{1, 3}, {1, 3}}, 0.5)[0], 0.0);
  EXPECT_DOUBLE_EQ(off_peak_share(fc, {{1, 3}, {1, 3}}, 0.5)[1], 0.0);
}
