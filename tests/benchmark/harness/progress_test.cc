#include "benchmark/harness/progress.h"

#include <gtest/gtest.h>

namespace zsn::bench {
namespace {

// Off a terminal: a line at the first count past each tenth and at the end.
TEST(Progress, ALineEveryTenthOffATerminal) {
  const Progress p("quick", 282, false);
  std::vector<size_t> at;
  for (size_t done = 1; done <= 282; ++done) {
    if (p.Milestone(done)) at.push_back(done);
  }
  EXPECT_EQ(at, (std::vector<size_t>{29, 57, 85, 113, 141, 170, 198, 226, 254, 282}));
  const Progress small("x", 3, false);
  EXPECT_TRUE(small.Milestone(1));
  EXPECT_TRUE(small.Milestone(3));
}

TEST(Progress, LineHasTheCountRateAndTimeLeft) {
  const Progress p("tiny", 8, false, "cases");
  EXPECT_EQ(p.Line(2, 4.0), "tiny [#######                       ] 2/8  0.50 cases/s  ETA 12 s");
}

}  // namespace
}  // namespace zsn::bench
