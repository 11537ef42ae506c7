#include "benchmark/harness/paired.h"

#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace zsn::bench {
namespace {

// A and B share e1..e3 (e4 only A ran, e5 only B). Differences A - B:
// SR 0, -1, +1 (mean 0); SPL 0.1, -0.6, 0.8 (mean 0.1); SUC only on e1,
// where both have one: 0.2. Discordant: e3 only A, e2 only B: p = 1.
TEST(Paired, DifferencesOverTheEpisodesBothRan) {
  ScoresByEpisode a, b;
  a["e1"] = {1.0, 0.5, 0.6, 0.7, 0.4};
  a["e2"] = {0.0, 0.0, 0.2, std::nullopt, std::nullopt};
  a["e3"] = {1.0, 0.8, 0.8, std::nullopt, std::nullopt};
  a["e4"] = {1.0, 1.0, 1.0, std::nullopt, std::nullopt};
  b["e1"] = {1.0, 0.4, 0.5, 0.5, 0.1};
  b["e2"] = {1.0, 0.6, 0.6, 0.9, std::nullopt};
  b["e3"] = {0.0, 0.0, 0.3, std::nullopt, std::nullopt};
  b["e5"] = {1.0, 1.0, 1.0, std::nullopt, std::nullopt};
  const PairedComparison c = ComparePaired("a", a, "b", b, 5);
  EXPECT_EQ(c.n, 3);
  EXPECT_NEAR(c.sr.mean, 0.0, 1e-12);
  EXPECT_NEAR(c.spl.mean, 0.1, 1e-12);
  EXPECT_NEAR(c.soft_spl.mean, (0.1 - 0.4 + 0.5) / 3.0, 1e-12);
  EXPECT_LE(c.spl.lo, c.spl.mean);
  EXPECT_GE(c.spl.hi, c.spl.mean);
  EXPECT_EQ(c.suc.n, 1);
  EXPECT_NEAR(c.suc.mean, 0.2, 1e-12);
  EXPECT_EQ(c.epp.n, 1);
  EXPECT_NEAR(c.epp.mean, 0.3, 1e-12);
  EXPECT_EQ(c.mcnemar.a_only, 1);
  EXPECT_EQ(c.mcnemar.b_only, 1);
  EXPECT_DOUBLE_EQ(c.mcnemar.p, 1.0);
}

// A succeeds on all four episodes, B on none: SR +1 with the interval [1, 1];
// McNemar 4 against 0: 2 / 16. No room maps: the SUC and EPP fields are empty.
TEST(Paired, RowOfAConstantDifference) {
  ScoresByEpisode a, b;
  for (const char* id : {"x:0", "x:1", "y:0", "y:1"}) {
    a[id] = {1.0, 0.5, 0.5, std::nullopt, std::nullopt};
    b[id] = {0.0, 0.0, 0.25, std::nullopt, std::nullopt};
  }
  const PairedComparison c = ComparePaired("ours", a, "frontier", b, 1);
  EXPECT_EQ(PairedRow(c),
            "ours,frontier,4,1.000000,1.000000,1.000000,0.500000,0.500000,0.500000,0.250000,0.250000,0.250000,"
            "0,,,,,,,4,0,0.125000,4,0.000000,0.000000,0.000000,1.000000,1.000000");
  EXPECT_NE(FormatComparison(c).find("exact p = 0.125"), std::string::npos) << FormatComparison(c);
}

// Four houses of five episodes; A - B in success: house 1 +1 on every
// episode, house 2 -1, house 3 +1, house 4 0: mean 0.25. By house the residual
// sums are 3.75, -6.25, 3.75, -1.25: SE^2 = 4/3 * 68.75 / 400, MDD (t(0.975,
// 3) + t(0.8, 3)) * 0.478714 = 4.160918 * 0.478714 = 1.99189: four houses
// could miss even a difference of 100 points. The house bootstrap's interval
// is wider than the episode bootstrap's, and neither can tell.
TEST(Paired, IntervalsAndPowerByHouse) {
  ScoresByEpisode a, b;
  const double diff[] = {1.0, -1.0, 1.0, 0.0};
  std::vector<double> episode_diffs;
  for (int h = 0; h < 4; ++h) {
    for (int e = 0; e < 5; ++e) {
      const std::string id = "h" + std::to_string(h) + ":" + std::to_string(e);
      const double sa = diff[h] > 0 ? 1.0 : 0.0, sb = diff[h] < 0 ? 1.0 : 0.0;
      a[id] = {sa, 0.5 * sa, 0.5 * sa, std::nullopt, std::nullopt, "h" + std::to_string(h)};
      b[id] = {sb, 0.5 * sb, 0.5 * sb, std::nullopt, std::nullopt, "h" + std::to_string(h)};
      episode_diffs.push_back(sa - sb);
    }
  }
  const PairedComparison c = ComparePaired("a", a, "b", b, 9);
  EXPECT_EQ(c.n, 20);
  EXPECT_EQ(c.houses, 4);
  EXPECT_DOUBLE_EQ(c.sr.mean, 0.25);
  EXPECT_NEAR(c.sr_power.se, std::sqrt(4.0 / 3.0 * 68.75 / 400.0), 1e-12);
  EXPECT_NEAR(c.sr_power.mdd, 1.99189, 1e-4);
  EXPECT_NEAR(c.spl_power.mdd, 0.5 * 1.99189, 1e-4);
  const MeanInterval episodes = BootstrapMean(episode_diffs, 9);
  EXPECT_GT(c.sr.hi - c.sr.lo, 1.5 * (episodes.hi - episodes.lo));
  EXPECT_EQ(Verdict(c.sr, c.sr_power), "cannot tell (even 100 pts could go unseen)");
  EXPECT_EQ(Verdict(c.spl, c.spl_power), "cannot tell (under 99.6 pts)");
  EXPECT_EQ(c.mcnemar.a_only, 10);
  EXPECT_EQ(c.mcnemar.b_only, 5);
  EXPECT_NE(FormatComparison(c).find("in 4 houses"), std::string::npos) << FormatComparison(c);
  EXPECT_NE(FormatComparison(c).find("smallest detectable 199.2 pts"), std::string::npos) << FormatComparison(c);
}

TEST(Paired, VerdictSaysDiffersOnlyClearOfZero) {
  Power p;
  p.mdd = 0.08;
  MeanInterval d;
  d.n = 10;
  d.mean = 0.1;
  d.lo = 0.02;
  d.hi = 0.18;
  EXPECT_EQ(Verdict(d, p), "differs");
  d.lo = -0.01;
  EXPECT_EQ(Verdict(d, p), "cannot tell (under 8.0 pts)");
  p.mdd = 0.0;  // every paired difference 0
  d.mean = d.lo = d.hi = 0.0;
  EXPECT_EQ(Verdict(d, p), "no difference in any episode");
  // One house: a point "interval" clear of 0 is no evidence.
  p.mdd = std::numeric_limits<double>::infinity();
  d.mean = d.lo = d.hi = -0.141;
  EXPECT_EQ(Verdict(d, p), "cannot tell (too few houses for any power)");
  d.n = 0;
  EXPECT_EQ(Verdict(d, p), "");
}

TEST(Paired, ReadsScoresByHeaderAndNamesBadFiles) {
  const auto scores = ReadScores(
      "config,episode_id,success,spl,soft_spl,suc,epp\n"
      "frontier,h:0,1,0.5,0.6,,\n"
      "eam,h:0,0,0,0.1,0.8,0.4\n",
      "e.csv");
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_DOUBLE_EQ(scores.at("frontier").at("h:0").spl, 0.5);
  EXPECT_FALSE(scores.at("frontier").at("h:0").suc.has_value());
  EXPECT_DOUBLE_EQ(*scores.at("eam").at("h:0").suc, 0.8);
  EXPECT_EQ(scores.at("eam").at("h:0").house, "h");  // no scene column: the id before its last ':'
  EXPECT_EQ(ReadScores("config,episode_id,scene,success,spl,soft_spl,suc,epp\nf,a:b:3,s.json,1,0.5,0.6,,\n", "s.csv")
                .at("f")
                .at("a:b:3")
                .house,
            "s.json");
  try {
    ReadScores("config,episode_id,success\nf,h:0,1\n", "old.csv");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("old.csv: no column 'spl'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadScores("config,episode_id,success,spl,soft_spl,suc,epp\nf,h:0,yes,0,0,,\n", "bad.csv"), FormatError);
  EXPECT_THROW(ReadScores("config,episode_id,success,spl,soft_spl,suc,epp\nf,h:0,1\n", "short.csv"), FormatError);
}

}  // namespace
}  // namespace zsn::bench
