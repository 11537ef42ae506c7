#include "benchmark/harness/paired.h"

#include <gtest/gtest.h>

#include "sim/api/error.h"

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
            "0,,,,,,,4,0,0.125000");
  EXPECT_NE(FormatComparison(c).find("exact p = 0.125"), std::string::npos) << FormatComparison(c);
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
