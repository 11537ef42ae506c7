#include "agent/eam/plan_window.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace zsn::agent::eam {
namespace {

// A 6 m x 4 m map of 0.2 m cells from (-1, 2); a 4 x 4 window of 0.25 m
// around (0.1, 3.1), whose edges lie on map-cell edges.
GridGeometry Map() { return {Eigen::Vector2d(-1.0, 2.0), 0.2, 20, 30}; }
PlanWindow Window() { return {Eigen::Vector2d(0.1, 3.1), 4, 0.25}; }

TEST(PlanWindow, RowZeroIsNorthAndIndexOfInvertsCenter) {
  const PlanWindow w = Window();
  EXPECT_NEAR(w.Center(0, 0).x(), -0.275, 1e-12);
  EXPECT_NEAR(w.Center(0, 0).y(), 3.475, 1e-12);  // the top row is the northern edge
  EXPECT_NEAR(w.Center(3, 3).y(), 2.725, 1e-12);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(w.IndexOf(w.Center(r, c)), r * 4 + c);
  }
  EXPECT_EQ(w.IndexOf(Eigen::Vector2d(0.7, 3.1)), -1);
  EXPECT_EQ(w.IndexOf(Eigen::Vector2d(0.1, 2.5)), -1);
}

TEST(PlanWindow, NearestCellBothWaysAgree) {
  const GridGeometry m = Map();
  const PlanWindow w = Window();
  const std::vector<int> to_map = WindowToMap(w, m);
  const std::vector<int> to_window = MapToWindow(m, w);
  ASSERT_EQ(to_map.size(), 16u);
  ASSERT_EQ(to_window.size(), 600u);
  for (int j = 0; j < 16; ++j) {
    ASSERT_GE(to_map[j], 0);
    // The map cell holding a window cell's centre lies (its centre) within one map cell of it.
    const int mr = to_map[j] / m.cols, mc = to_map[j] % m.cols;
    const Eigen::Vector2d mp = m.origin + Eigen::Vector2d((mc + 0.5) * m.cell, (mr + 0.5) * m.cell);
    EXPECT_LE((mp - w.Center(j / 4, j % 4)).cwiseAbs().maxCoeff(), 0.5 * m.cell + 1e-9);
  }
  int inside = 0;
  for (int v : to_window) inside += v >= 0;
  EXPECT_EQ(inside, 25);  // the 1 m window holds 5 x 5 map-cell centres
  // A window bigger than the map: cells off the map are -1.
  const PlanWindow big{Eigen::Vector2d(-1.0, 2.0), 8, 0.25};
  const std::vector<int> off = WindowToMap(big, m);
  EXPECT_EQ(off[0], -1);
  EXPECT_GE(off[7], 0);  // the north-east corner lies on the map
}

TEST(PlanWindow, CoverListsEveryOverlappedMapCell) {
  const GridGeometry m = Map();
  const PlanWindow w = Window();
  const auto cover = WindowCover(w, m);
  ASSERT_EQ(cover.size(), 16u);
  const std::vector<int> to_map = WindowToMap(w, m);
  std::vector<int> all;
  for (int j = 0; j < 16; ++j) {
    EXPECT_GE(cover[j].size(), 1u);
    EXPECT_LE(cover[j].size(), 4u);  // 0.25 m squares over 0.2 m cells: at most 2 x 2
    EXPECT_NE(std::find(cover[j].begin(), cover[j].end(), to_map[j]), cover[j].end());
    all.insert(all.end(), cover[j].begin(), cover[j].end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  EXPECT_EQ(all.size(), 25u);  // the window's 1 m x 1 m square spans exactly 5 x 5 map cells here
}

}  // namespace
}  // namespace zsn::agent::eam
