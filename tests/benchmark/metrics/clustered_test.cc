#include "benchmark/metrics/clustered.h"

#include <gtest/gtest.h>

#include <cmath>

namespace zsn::bench {
namespace {

// Four houses of five episodes, every episode of a house alike: A and C
// succeed everywhere, B and D nowhere. N = 20, mean 0.5.
//   independent: variance 5 / 19, SE^2 = 5 / 19 / 20 = 1 / 76;
//   by house: residual sums +-2.5, 4 * 6.25 = 25, SE^2 = 4/3 * 25 / 400 = 1 / 12;
//   design effect 76 / 12, ICC (76/12 - 1) / 4 = 4/3; MDD (t(0.975, 3) +
//   t(0.8, 3)) * sqrt(1/12) = (3.182446 + 0.978472) * 0.288675 = 1.201154.
void FourHouses(std::vector<double>& v, std::vector<std::string>& c) {
  for (const char* h : {"A", "B", "C", "D"}) {
    for (int i = 0; i < 5; ++i) {
      v.push_back(h[0] == 'A' || h[0] == 'C' ? 1.0 : 0.0);
      c.push_back(h);
    }
  }
}

TEST(Clustered, PowerOfHousesOfAlikeEpisodesByHand) {
  std::vector<double> v;
  std::vector<std::string> c;
  FourHouses(v, c);
  const Power p = ClusteredPower(v, c);
  EXPECT_EQ(p.n, 20);
  EXPECT_EQ(p.clusters, 4);
  EXPECT_DOUBLE_EQ(p.mean, 0.5);
  EXPECT_NEAR(p.variance, 5.0 / 19.0, 1e-12);
  EXPECT_NEAR(p.se_independent, std::sqrt(1.0 / 76.0), 1e-12);
  EXPECT_NEAR(p.se, std::sqrt(1.0 / 12.0), 1e-12);
  EXPECT_NEAR(p.design_effect, 76.0 / 12.0, 1e-9);
  EXPECT_NEAR(p.icc, (76.0 / 12.0 - 1.0) / 4.0, 1e-9);
  EXPECT_NEAR(p.mdd, (3.182446 + 0.978472) * std::sqrt(1.0 / 12.0), 1e-5);
}

TEST(Clustered, ClusteringWidensTheBootstrapInterval) {
  std::vector<double> v;
  std::vector<std::string> c;
  FourHouses(v, c);
  const MeanInterval episodes = BootstrapMean(v, 3);
  const MeanInterval houses = ClusterBootstrapMean(v, c, 3);
  EXPECT_DOUBLE_EQ(houses.mean, 0.5);
  EXPECT_EQ(houses.n, 20);
  // Resampled by episode: about 0.5 +- 1.96 * 0.115 = [0.28, 0.72]; by house
  // the mean of four draws of 0 or 1: 0.25 steps, 2.5% / 97.5% at 0 and 1.
  EXPECT_GT(episodes.lo, 0.2);
  EXPECT_LT(episodes.hi, 0.8);
  EXPECT_DOUBLE_EQ(houses.lo, 0.0);
  EXPECT_DOUBLE_EQ(houses.hi, 1.0);
}

// With one episode a house the house bootstrap is the episode bootstrap, draw for draw.
TEST(Clustered, OneEpisodeAHouseIsTheEpisodeBootstrap) {
  const std::vector<double> v = {0.1, 0.9, 0.4, 0.4, 0.0, 1.0, 0.7};
  const std::vector<std::string> c = {"a", "b", "c", "d", "e", "f", "g"};
  const MeanInterval x = BootstrapMean(v, 17), y = ClusterBootstrapMean(v, c, 17);
  EXPECT_EQ(x.mean, y.mean);
  EXPECT_EQ(x.lo, y.lo);
  EXPECT_EQ(x.hi, y.hi);
  const Power p = ClusteredPower(v, c);
  EXPECT_NEAR(p.design_effect, 1.0, 1e-12);  // CR1 with k = N is the independent variance
  EXPECT_NEAR(p.se, p.se_independent, 1e-12);
  EXPECT_DOUBLE_EQ(p.icc, 0.0);
}

TEST(Clustered, NoPowerWithOneHouseOrNoEpisodes) {
  EXPECT_TRUE(std::isinf(ClusteredPower({1.0, 0.0, 1.0}, {"h", "h", "h"}).mdd));
  EXPECT_TRUE(std::isinf(ClusteredPower({}, {}).mdd));
  EXPECT_EQ(ClusterBootstrapMean({}, {}, 1).n, 0);
}

// Student's t from the tables: 3 and 30 degrees of freedom; near the normal's at 1e5.
TEST(Clustered, StudentQuantiles) {
  EXPECT_NEAR(StudentQuantile(0.975, 3), 3.182446, 1e-5);
  EXPECT_NEAR(StudentQuantile(0.8, 3), 0.978472, 1e-5);
  EXPECT_NEAR(StudentQuantile(0.975, 30), 2.042272, 1e-5);
  EXPECT_NEAR(StudentQuantile(0.8, 30), 0.853767, 1e-5);
  EXPECT_NEAR(StudentQuantile(0.975, 1), 12.706205, 1e-4);
  EXPECT_NEAR(StudentQuantile(0.025, 3), -3.182446, 1e-5);
  EXPECT_NEAR(StudentQuantile(0.975, 1e5), NormalQuantile(0.975), 1e-4);
}

TEST(Clustered, NormalQuantiles) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959964, 1e-6);
  EXPECT_NEAR(NormalQuantile(0.8), 0.841621, 1e-6);
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.025), -1.959964, 1e-6);
}

// Independent episodes of variance 1/4 (a coin), an MDD of 0.1, one episode a
// house: k = (t(0.975, k-1) + t(0.8, k-1))^2 * 0.25 / 0.01; at k = 199 the t
// factor is 1.9720 + 0.8434 = 2.8154, 2.8154^2 * 25 = 198.2 -> 199 (the
// normal's 2.8016 would give 197). Two a house, ICC 0: half the variance, at
// k = 101 (1.9840 + 0.8452)^2 * 12.5 = 100.05 -> 101.
TEST(Clustered, HousesNeededByHand) {
  Power p;
  p.variance = 0.25;
  p.icc = 0.0;
  EXPECT_DOUBLE_EQ(HousesNeeded(p, 0.1, 1), 199.0);
  EXPECT_DOUBLE_EQ(HousesNeeded(p, 0.1, 2), 101.0);
  // ICC 1: a house's episodes say no more than one of them.
  p.icc = 1.0;
  EXPECT_DOUBLE_EQ(HousesNeeded(p, 0.1, 5), 199.0);
  EXPECT_TRUE(std::isinf(HousesNeeded(p, 0.0, 5)));
}

}  // namespace
}  // namespace zsn::bench
