// The breakdown, the upper bounds and the sweep curves on hand-made rows.
#include "benchmark/harness/controls.h"

#include <gtest/gtest.h>

namespace zsn::bench {
namespace {

const char* kHeader = "config,episode_id,scene,target,d0,success,spl,soft_spl,suc,epp,house_rooms,target_instances,rooms_to_target\n";

// Six episodes, one a house. A and B tie on e1 and e4, A alone succeeds on e2
// and e3 (two rooms away), both on e5 (A's SPL 0.1 higher), B alone on e6
// (no door path to the target).
std::string Rows() {
  const char* episodes[][6] = {
      // id, scene, target, d0, house_rooms, target_instances
      {"e1", "h1", "toilet", "3", "4", "1"},  {"e2", "h2", "bed", "12", "8", "2"},
      {"e3", "h3", "bed", "18", "8", "1"},    {"e4", "h4", "toilet", "4", "5", "1"},
      {"e5", "h5", "toilet", "16", "11", "4"}, {"e6", "h6", "tv_monitor", "26", "14", "2"}};
  const char* rooms_to_target[] = {"0", "2", "2", "0", "3", "-1"};
  const double a[][2] = {{1, 0.5}, {1, 0.4}, {1, 0.6}, {0, 0}, {1, 0.3}, {0, 0}};
  const double b[][2] = {{1, 0.5}, {0, 0}, {0, 0}, {0, 0}, {1, 0.2}, {1, 0.5}};
  std::string csv = kHeader;
  for (const auto& [name, scores] : {std::make_pair("A", a), std::make_pair("B", b)}) {
    for (int i = 0; i < 6; ++i) {
      const auto& e = episodes[i];
      csv += std::string(name) + "," + e[0] + "," + e[1] + "," + e[2] + "," + e[3] + "," +
             std::to_string(scores[i][0]) + "," + std::to_string(scores[i][1]) + "," + std::to_string(scores[i][1]) +
             ",,," + e[4] + "," + e[5] + "," + rooms_to_target[i] + "\n";
    }
  }
  return csv;
}

const BreakdownRow* Find(const std::vector<BreakdownRow>& rows, const std::string& dimension, const std::string& group) {
  for (const BreakdownRow& r : rows) {
    if (r.dimension == dimension && r.group == group) return &r;
  }
  return nullptr;
}

TEST(Breakdown, PairedDifferencesWithinGroups) {
  const std::vector<BreakdownRow> rows = Breakdown(ParseCsvTable(Rows(), "rows"), "A", "B", 11);
  const BreakdownRow* two = Find(rows, "rooms to the target", "2");
  ASSERT_NE(two, nullptr);
  EXPECT_EQ(two->comparison.n, 2);
  EXPECT_EQ(two->comparison.houses, 2);
  EXPECT_DOUBLE_EQ(two->comparison.sr.mean, 1.0);
  EXPECT_NEAR(two->comparison.spl.mean, 0.5, 1e-9);
  const BreakdownRow* same = Find(rows, "rooms to the target", "0");
  ASSERT_NE(same, nullptr);
  EXPECT_EQ(same->comparison.n, 2);
  EXPECT_DOUBLE_EQ(same->comparison.sr.mean, 0.0);
  const BreakdownRow* none = Find(rows, "rooms to the target", "no door path");
  ASSERT_NE(none, nullptr);
  EXPECT_DOUBLE_EQ(none->comparison.sr.mean, -1.0);
  const BreakdownRow* mid = Find(rows, "d0", "15-20 m");  // e3 and e5
  ASSERT_NE(mid, nullptr);
  EXPECT_EQ(mid->comparison.n, 2);
  EXPECT_NEAR(mid->comparison.sr.mean, 0.5, 1e-9);
  EXPECT_NEAR(mid->comparison.spl.mean, 0.35, 1e-9);
  EXPECT_EQ(Find(rows, "d0", "5-10 m"), nullptr);  // no episode there
  EXPECT_EQ(Find(rows, "house rooms", "7-9")->comparison.n, 2);
  EXPECT_EQ(Find(rows, "house rooms", "4-6")->comparison.n, 2);
  EXPECT_DOUBLE_EQ(Find(rows, "house rooms", "13+")->comparison.sr.mean, -1.0);
  EXPECT_EQ(Find(rows, "target instances", "1")->comparison.n, 3);
  EXPECT_EQ(Find(rows, "target instances", "4+")->comparison.n, 1);
  EXPECT_EQ(Find(rows, "target", "bed")->comparison.n, 2);
  EXPECT_DOUBLE_EQ(Find(rows, "target", "bed")->comparison.sr.mean, 1.0);
  // Groups in order within a dimension.
  std::vector<std::string> d0;
  for (const BreakdownRow& r : rows) {
    if (r.dimension == "d0") d0.push_back(r.group);
  }
  EXPECT_EQ(d0, (std::vector<std::string>{"0-5 m", "10-15 m", "15-20 m", "25-30 m"}));
  // The CSV and the report's table of one pair.
  const CsvTable t = ParseCsvTable(BreakdownCsv(rows), "breakdown.csv");
  EXPECT_EQ(t.rows.size(), rows.size());
  const TextTable table = BreakdownTable(t, "A", "B");
  ASSERT_EQ(table.rows.size(), rows.size());
  EXPECT_TRUE(BreakdownTable(t, "B", "A").rows.empty());
}

TEST(Breakdown, AFolderWithoutTheContextColumnsHasTheD0AndTargetGroups) {
  const std::string csv = "config,episode_id,scene,target,d0,success,spl,soft_spl\n"
                          "A,e1,h1,bed,3,1,0.5,0.5\nB,e1,h1,bed,3,0,0,0\n";
  const std::vector<BreakdownRow> rows = Breakdown(ParseCsvTable(csv, "old"), "A", "B", 11);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].dimension, "d0");
  EXPECT_EQ(rows[1].dimension, "target");
}

// A row whose scene did not load has no context: the episode takes the
// other configuration's, and a row without any falls in no group.
TEST(Breakdown, RowsWithoutTheirContext) {
  const std::string csv = std::string(kHeader) +
                          "A,e1,h1,bed,3,0,0,0,,,,,\nB,e1,h1,bed,3,1,0.5,0.5,,,5,1,2\n"
                          "A,e2,h2,bed,3,0,0,0,,,,,\nB,e2,h2,bed,3,1,0.5,0.5,,,,,\n";
  const std::vector<BreakdownRow> rows = Breakdown(ParseCsvTable(csv, "rows"), "A", "B", 11);
  const BreakdownRow* two = Find(rows, "rooms to the target", "2");
  ASSERT_NE(two, nullptr);
  EXPECT_EQ(two->comparison.n, 1);  // e1 only
  EXPECT_DOUBLE_EQ(two->comparison.sr.mean, -1.0);
  EXPECT_EQ(Find(rows, "d0", "0-5 m")->comparison.n, 2);  // d0 is in every row
  int rooms = 0;
  for (const BreakdownRow& r : rows) rooms += r.dimension == "house rooms" ? r.comparison.n : 0;
  EXPECT_EQ(rooms, 1);
}

Suite ThreeConfigs() {
  Suite s;
  s.seed = 0;
  for (const char* name : {"f", "e", "o"}) {
    SuiteConfig c;
    c.name = name;
    c.policy = std::string(name) == "f" ? "frontier" : "eam-frontier";
    if (c.name == "o") c.oracles = {"rooms"};
    s.configs.push_back(c);
  }
  return s;
}

TEST(UpperBounds, EachOracleAgainstItsAgentAndTheReference) {
  const std::string csv = std::string(kHeader) +
                          "f,e1,h1,bed,5,0,0,0,,,4,1,1\nf,e2,h2,bed,5,0,0,0,,,4,1,1\nf,e3,h3,bed,5,1,0.5,0.5,,,4,1,1\n"
                          "e,e1,h1,bed,5,0,0,0,,,4,1,1\ne,e2,h2,bed,5,1,0.4,0.4,,,4,1,1\ne,e3,h3,bed,5,1,0.5,0.5,,,4,1,1\n"
                          "o,e1,h1,bed,5,1,0.7,0.7,,,4,1,1\no,e2,h2,bed,5,1,0.7,0.7,,,4,1,1\no,e3,h3,bed,5,1,0.5,0.5,,,4,1,1\n";
  const Suite s = ThreeConfigs();
  const std::vector<UpperBound> u = UpperBounds(s, csv, "rows");
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].config, "o");
  EXPECT_EQ(u[0].bounds, "e");
  EXPECT_EQ(u[0].reference, "f");
  EXPECT_EQ(u[0].oracles, "rooms");
  EXPECT_EQ(u[0].against_bound.n, 3);
  EXPECT_NEAR(u[0].against_bound.sr.mean, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(u[0].against_bound.spl.mean, (0.7 + 0.3 + 0.0) / 3.0, 1e-9);
  EXPECT_NEAR(u[0].against_reference.sr.mean, 2.0 / 3.0, 1e-9);
  const TextTable t = UpperBoundsTable(ParseCsvTable(UpperBoundsCsv(u), "upper_bounds.csv"));
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][2], "e");
  EXPECT_EQ(t.rows[0][4].substr(0, 5), "+33.3");
  EXPECT_EQ(t.rows[0][7].substr(0, 5), "+66.7");
  // The pairs of breakdown.csv: each against the reference, the oracle also against its agent.
  EXPECT_EQ(BreakdownPairs(s), (std::vector<std::pair<std::string, std::string>>{{"e", "f"}, {"o", "f"}, {"o", "e"}}));
}

TEST(SweepCurves, AHouseFilterPointIsItsBasesRowsInThoseHouses) {
  Suite s;
  SuiteConfig a;
  a.name = "A";
  a.policy = "frontier";
  s.configs = {a};
  Sweep w;
  w.param = "house_rooms";
  w.values = {"4-6", "7-"};
  w.bases = {"A"};
  w.houses = true;
  w.points = {{"A", "4-6", "A"}, {"A", "7-", "A"}};
  s.sweeps = {w};
  const std::vector<SweepCurvePoint> c = SweepCurves(s, ParseCsvTable(Rows(), "rows"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].n, 2);  // e1 (4 rooms), e4 (5)
  EXPECT_DOUBLE_EQ(c[0].sr.mean, 0.5);
  EXPECT_EQ(c[1].n, 4);  // e2, e3 (8), e5 (11), e6 (14)
  EXPECT_DOUBLE_EQ(c[1].sr.mean, 0.75);
  EXPECT_EQ(c[1].houses, 4);
  EXPECT_NEAR(c[1].spl.mean, (0.4 + 0.6 + 0.3) / 4.0, 1e-9);
  const CsvTable t = ParseCsvTable(SweepsCsv(c), "sweeps.csv");
  EXPECT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][t.Need("value")], "7-");
}

}  // namespace
}  // namespace zsn::bench
