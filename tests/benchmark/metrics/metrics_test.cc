#include "benchmark/metrics/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace zsn::bench {
namespace {

TEST(Metrics, ASuccessfulDetour) {
  // d0 = 4 m, walked 5 m, stopped 5 cm from a view point: S = 1, SPL = 4/5.
  const EpisodeMetrics m = ComputeMetrics({true, 4.0, 0.05, 5.0, 20, 1});
  EXPECT_TRUE(m.success);
  EXPECT_DOUBLE_EQ(m.spl, 0.8);
  EXPECT_DOUBLE_EQ(m.soft_spl, (1.0 - 0.05 / 4.0) * 0.8);
  EXPECT_DOUBLE_EQ(m.dtg, 0.05);
}

TEST(Metrics, ShorterThanD0CountsAsD0) {
  // A path shorter than d0 (possible on the grid) gives efficiency 1, not more.
  const EpisodeMetrics m = ComputeMetrics({true, 4.0, 0.0, 3.9, 16, 0});
  EXPECT_DOUBLE_EQ(m.spl, 1.0);
}

TEST(Metrics, StoppingTooFarOrNotStoppingFails) {
  // 0.1 m is not below the 0.1 m success distance.
  EXPECT_FALSE(ComputeMetrics({true, 4.0, 0.1, 4.0, 16, 0}).success);
  const EpisodeMetrics far = ComputeMetrics({true, 4.0, 1.0, 6.0, 24, 0});
  EXPECT_FALSE(far.success);
  EXPECT_DOUBLE_EQ(far.spl, 0.0);
  EXPECT_DOUBLE_EQ(far.soft_spl, 0.75 * (4.0 / 6.0));  // progress 3 of 4 m
  // Never called stop, though standing on the goal.
  const EpisodeMetrics no_stop = ComputeMetrics({false, 4.0, 0.0, 4.0, 500, 3});
  EXPECT_FALSE(no_stop.success);
  EXPECT_DOUBLE_EQ(no_stop.soft_spl, 1.0);
  // Further than at the start: no progress.
  EXPECT_DOUBLE_EQ(ComputeMetrics({true, 2.0, 3.0, 5.0, 20, 0}).soft_spl, 0.0);
  // Ended somewhere the goal cannot be reached from.
  const EpisodeMetrics lost = ComputeMetrics({true, 2.0, std::numeric_limits<double>::infinity(), 5.0, 20, 0});
  EXPECT_FALSE(lost.success);
  EXPECT_DOUBLE_EQ(lost.soft_spl, 0.0);
  // A looser success distance changes the verdict.
  EXPECT_TRUE(ComputeMetrics({true, 4.0, 0.5, 4.0, 16, 0}, 1.0).success);
}

TEST(Metrics, BootstrapIntervalsBracketTheMean) {
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i % 4 == 0 ? 1.0 : 0.0);  // mean 0.25
  const MeanInterval a = BootstrapMean(v, 7);
  EXPECT_DOUBLE_EQ(a.mean, 0.25);
  EXPECT_EQ(a.n, 100);
  EXPECT_LT(a.lo, 0.25);
  EXPECT_GT(a.hi, 0.25);
  // Binomial standard error sqrt(.25 * .75 / 100) = 0.043: the 95% interval is about +-0.085.
  EXPECT_NEAR(a.hi - a.lo, 2 * 1.96 * 0.0433, 0.03);
  const MeanInterval b = BootstrapMean(v, 7);
  EXPECT_EQ(a.lo, b.lo);  // seeded
  EXPECT_EQ(BootstrapMean({}, 1).n, 0);
  const MeanInterval c = BootstrapMean({0.5, 0.5, 0.5}, 3);
  EXPECT_DOUBLE_EQ(c.lo, 0.5);
  EXPECT_DOUBLE_EQ(c.hi, 0.5);
}

// Exact two-sided tails by hand: n = 7 discordant pairs, 1 against 6:
// 2 (C(7,0) + C(7,1)) / 2^7 = 16/128; 0 against 5: 2 / 32; 10 against 0:
// 2 / 1024; 3 against 3 is capped at 1; no discordant pairs: 1.
TEST(Metrics, ExactMcNemarTails) {
  EXPECT_NEAR(ExactMcNemar(1, 6).p, 0.125, 1e-12);
  EXPECT_NEAR(ExactMcNemar(6, 1).p, 0.125, 1e-12);
  EXPECT_NEAR(ExactMcNemar(0, 5).p, 0.0625, 1e-12);
  EXPECT_NEAR(ExactMcNemar(10, 0).p, 2.0 / 1024.0, 1e-12);
  EXPECT_DOUBLE_EQ(ExactMcNemar(3, 3).p, 1.0);
  EXPECT_DOUBLE_EQ(ExactMcNemar(0, 0).p, 1.0);
  EXPECT_EQ(ExactMcNemar(2, 9).a_only, 2);
  EXPECT_EQ(ExactMcNemar(2, 9).b_only, 9);
  // A large n stays finite: 400 against 600 is far in the tail.
  EXPECT_LT(ExactMcNemar(400, 600).p, 1e-9);
  EXPECT_GT(ExactMcNemar(400, 600).p, 0.0);
}

}  // namespace
}  // namespace zsn::bench
