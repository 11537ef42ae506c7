#include "benchmark/harness/calibration.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

namespace zsn::bench {
namespace {

const char* kEpisodes =
    "config,episode_id,scene\n"
    "mhr,a,h1\n"
    "mhr,b,h2\n"
    "mhr,c,h2\n"
    "oracle,a,h1\n"
    "frontier,a,h1\n";

std::string Line(const std::string& config, const std::string& id, const std::string& goals) {
  return "{\"config\":\"" + config + "\",\"episode_id\":\"" + id + "\",\"poses\":[[0,0,0]]" +
         (goals.empty() ? "" : ",\"goals\":" + goals) + "}";
}

// (CsvNum writes 6 decimals.)
// The row of `config` for chances in [lo, hi) (the "all" row: [0, 1]).
std::vector<std::string> Bin(const std::string& csv, const std::string& config, double lo, double hi) {
  const CsvTable t = ParseCsvTable(csv, "calibration.csv");
  for (const std::vector<std::string>& f : t.rows) {
    if (f[t.Need("config")] == config && std::abs(CsvNumber(f[t.Need("chance_lo")], "") - lo) < 1e-6 &&
        std::abs(CsvNumber(f[t.Need("chance_hi")], "") - hi) < 1e-6) {
      return f;
    }
  }
  return {};
}

TEST(Calibration, EachBinSetsTheChancesBesideWhereTheGoalsLed) {
  const CsvTable episodes = ParseCsvTable(kEpisodes, "episodes.csv");
  std::map<RowKey, std::string> traj;
  // mhr: four low goals (0.02-0.04) of which one led, two high (0.6, 0.8)
  // that both led, and one without an outcome (-1) that counts nowhere.
  traj[{"mhr", "a"}] = Line("mhr", "a", "[[3,0.02,0],[9,0.6,1],[12,0.9,-1]]");
  traj[{"mhr", "b"}] = Line("mhr", "b", "[[1,0.04,1],[5,0.03,0]]");
  traj[{"mhr", "c"}] = Line("mhr", "c", "[[2,0.02,0],[8,0.8,1]]");
  traj[{"oracle", "a"}] = Line("oracle", "a", "[[1,0.5,1]]");
  traj[{"frontier", "a"}] = Line("frontier", "a", "");  // no chances: no rows
  const std::string csv = CalibrationCsv(episodes, traj, {{"mhr", ""}, {"oracle", "rooms"}, {"frontier", ""}}, 1);
  const CsvTable t = ParseCsvTable(csv, "calibration.csv");
  const int c_goals = t.Need("goals"), c_chance = t.Need("mean_chance"), c_led = t.Need("led_share");
  const int c_lo = t.Need("led_lo"), c_hi = t.Need("led_hi"), c_brier = t.Need("brier"), c_priv = t.Need("privileged");
  // One "all" row and one per bin for each configuration with goals.
  EXPECT_EQ(t.rows.size(), 2 * (1 + CalibrationBins().size()));
  const std::vector<std::string> all = Bin(csv, "mhr", 0.0, 1.0);
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all[c_goals], "6");
  EXPECT_NEAR(CsvNumber(all[c_chance], ""), (0.02 + 0.6 + 0.04 + 0.03 + 0.02 + 0.8) / 6, 1e-6);
  EXPECT_NEAR(CsvNumber(all[c_led], ""), 3.0 / 6, 1e-6);
  const double brier = (0.02 * 0.02 + 0.4 * 0.4 + 0.96 * 0.96 + 0.03 * 0.03 + 0.02 * 0.02 + 0.2 * 0.2) / 6;
  EXPECT_NEAR(CsvNumber(all[c_brier], ""), brier, 1e-6);
  EXPECT_LE(CsvNumber(all[c_lo], ""), 0.5);
  EXPECT_GE(CsvNumber(all[c_hi], ""), 0.5);
  // [0, 0.05): the four low goals, one led; [0.05, 0.1): none, no share.
  const std::vector<std::string> low = Bin(csv, "mhr", 0.0, 0.05), empty = Bin(csv, "mhr", 0.05, 0.1);
  ASSERT_FALSE(low.empty());
  ASSERT_FALSE(empty.empty());
  EXPECT_EQ(low[c_goals], "4");
  EXPECT_NEAR(CsvNumber(low[c_led], ""), 0.25, 1e-6);
  EXPECT_EQ(empty[c_goals], "0");
  EXPECT_EQ(empty[c_led], "");
  // [0.5, 1]: 0.6 and 0.8, both led (and the oracle's 0.5, in its own rows, marked).
  const std::vector<std::string> high = Bin(csv, "mhr", 0.5, 1.0);
  ASSERT_FALSE(high.empty());
  EXPECT_EQ(high[c_goals], "2");
  EXPECT_NEAR(CsvNumber(high[c_led], ""), 1.0, 1e-6);
  const std::vector<std::string> oracle = Bin(csv, "oracle", 0.5, 1.0);
  ASSERT_FALSE(oracle.empty());
  EXPECT_EQ(oracle[c_goals], "1");
  EXPECT_EQ(oracle[c_priv], "rooms");
  EXPECT_TRUE(Bin(csv, "frontier", 0.0, 1.0).empty());
}

TEST(Calibration, AGoalOutOfRangeIsAnError) {
  const CsvTable episodes = ParseCsvTable(kEpisodes, "episodes.csv");
  for (const char* bad : {"[[3,1.5,0]]", "[[3,0.5,2]]", "[[3,0.5]]", "[[3,\"x\",0]]"}) {
    SCOPED_TRACE(bad);
    std::map<RowKey, std::string> traj{{{"mhr", "a"}, Line("mhr", "a", bad)}};
    EXPECT_THROW(CalibrationCsv(episodes, traj, {{"mhr", ""}}, 1), FormatError);
  }
}

}  // namespace
}  // namespace zsn::bench
