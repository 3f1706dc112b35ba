#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "core/runtime.h"

// The default thread count is the same on every machine (results depend on it).
TEST(Runtime, ThreadDefaultIsFixedAndZeroMeansAllCores) {
  EXPECT_EQ(ig::num_threads(), ig::kDefaultThreads);
  ig::set_num_threads(3);
  EXPECT_EQ(ig::num_threads(), 3);
  ig::set_num_threads(0);
  EXPECT_EQ(ig::num_threads(), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  ig::set_num_threads(ig::kDefaultThreads);
}
