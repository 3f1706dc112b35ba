// Per-dimension observation statistics over every frame of every episode.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "data/obs_stats.h"

using namespace ig;

namespace {
Episode with_obs(std::initializer_list<std::initializer_list<float>> rows) {
  Episode ep;
  const int64_t D = static_cast<int64_t>(rows.begin()->size());
  ep.obs = Array<float>({static_cast<int64_t>(rows.size()), D});
  int64_t r = 0;
  for (const auto& row : rows) {
    int64_t d = 0;
    for (float v : row) ep.obs.at(r, d++) = v;
    ++r;
  }
  return ep;
}
}  // namespace

TEST(ObsStats, PoolsEveryFrameOfEveryEpisode) {
  // Column 0 over all 4 frames: 1, 3, 5, 7 (mean 4, population var 5);
  // column 1 is constant.
  const std::vector<Episode> eps = {with_obs({{1, 2}, {3, 2}}), with_obs({{5, 2}, {7, 2}})};
  const ObsStats st = obs_stats(eps);
  ASSERT_EQ(st.mean.size(), 2u);
  EXPECT_DOUBLE_EQ(st.mean[0], 4.0);
  EXPECT_NEAR(st.inv_std[0], 1.0 / std::sqrt(5.0), 1e-12);
  EXPECT_DOUBLE_EQ(st.mean[1], 2.0);
  EXPECT_EQ(st.inv_std[1], 0.0);  // constant: standardises to exactly 0
}

TEST(ObsStats, RejectsAnEmptySet) { EXPECT_THROW(obs_stats({}), Error); }
