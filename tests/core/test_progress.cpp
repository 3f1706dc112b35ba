#include <gtest/gtest.h>

#include "core/progress.h"

TEST(Progress, LineShowsCountRateAndEta) {
  ig::Progress::set_quiet(true);
  ig::Progress p("demos", 10, "demo");
  p.advance(5);
  const std::string plain = p.render_line(false);
  EXPECT_NE(plain.find("demos: 5/10 demo"), std::string::npos) << plain;
  EXPECT_NE(plain.find("demo/s"), std::string::npos) << plain;
  EXPECT_NE(plain.find("ETA"), std::string::npos) << plain;
  const std::string bar = p.render_line(true);
  EXPECT_NE(bar.find("[###############...............]"), std::string::npos) << bar;
}
