#include "benchmark/harness/decisions.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace zsn::bench {
namespace {

// Three episodes in two houses of a reference and two configurations: "same"
// follows the reference everywhere, "other" in one episode of three.
const char* kEpisodes =
    "config,episode_id,scene,decisions,decisions_unlike_nearest,rooms_before_target\n"
    "ref,a,h1,10,0,3\n"
    "ref,b,h1,4,0,1\n"
    "ref,c,h2,5,0,\n"
    "same,a,h1,10,0,3\n"
    "same,b,h1,4,0,1\n"
    "same,c,h2,5,0,\n"
    "other,a,h1,10,5,1\n"
    "other,b,h1,4,2,1\n"
    "other,c,h2,0,0,2\n";

std::string Line(const std::string& config, const std::string& id, const std::string& poses) {
  return "{\"config\":\"" + config + "\",\"episode_id\":\"" + id + "\",\"poses\":" + poses + "}";
}

std::vector<std::string> Fields(const std::string& csv, const std::string& config) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(config + ",", 0) == 0) return SplitCsvLine(line);
  }
  return {};
}

TEST(Decisions, SameTrajectoriesUnlikeNearestAndRoomsBeforeTheTarget) {
  const CsvTable episodes = ParseCsvTable(kEpisodes, "episodes.csv");
  std::map<RowKey, std::string> traj;
  for (const char* c : {"ref", "same", "other"}) {
    traj[{c, "a"}] = Line(c, "a", std::string(c) == "other" ? "[[0,0,0],[100,0,0]]" : "[[0,0,0],[0,100,0]]");
    traj[{c, "b"}] = Line(c, "b", "[[5,5,0]]");
    traj[{c, "c"}] = Line(c, "c", "[[7,7,0]]");
  }
  const std::string csv = DecisionsCsv(episodes, traj, {"ref", "same", "other"}, "ref", 1);
  const CsvTable t = ParseCsvTable(csv, "decisions.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  const std::vector<std::string> ref = Fields(csv, "ref"), same = Fields(csv, "same"), other = Fields(csv, "other");
  const int c_same = t.Need("same_trajectory"), c_unlike = t.Need("unlike_nearest");
  const int c_rooms = t.Need("rooms_before_target"), c_diff = t.Need("rooms_before_target_diff");
  const int c_n = t.Need("rooms_n");
  EXPECT_EQ(ref[c_same], "");  // the reference is not compared with itself
  EXPECT_EQ(same[c_same], "3");
  EXPECT_EQ(other[c_same], "2");
  // Unlike nearest: the mean share over episodes with decisions (0.5 and 0.5).
  EXPECT_NEAR(CsvNumber(other[c_unlike], ""), 0.5, 1e-9);
  EXPECT_NEAR(CsvNumber(same[c_unlike], ""), 0.0, 1e-9);
  // Rooms before the target: the mean where known, and the paired difference
  // on the episodes both know (a: 1 - 3, b: 1 - 1).
  EXPECT_NEAR(CsvNumber(ref[c_rooms], ""), 2.0, 1e-9);
  EXPECT_NEAR(CsvNumber(other[c_diff], ""), -1.0, 1e-9);
  EXPECT_EQ(other[c_n], "2");
  EXPECT_NEAR(CsvNumber(same[c_diff], ""), 0.0, 1e-9);
}

// Rows of builds before the columns: the cells stay empty, nothing fails.
TEST(Decisions, RowsWithoutTheColumnsLeaveCellsEmpty) {
  const CsvTable episodes = ParseCsvTable("config,episode_id,scene\nref,a,h1\nx,a,h1\n", "episodes.csv");
  const std::string csv = DecisionsCsv(episodes, {}, {"ref", "x"}, "ref", 1);
  const CsvTable t = ParseCsvTable(csv, "decisions.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][t.Need("same_trajectory")], "");  // no trajectories: not compared, not "differs"
  EXPECT_EQ(t.rows[1][t.Need("unlike_nearest")], "");
  EXPECT_EQ(t.rows[1][t.Need("rooms_before_target_diff")], "");
  EXPECT_THROW(DecisionsCsv(episodes, {{{"ref", "a"}, "not json"}, {{"x", "a"}, "{}"}}, {"ref", "x"}, "ref", 1), FormatError);
}

}  // namespace
}  // namespace zsn::bench
