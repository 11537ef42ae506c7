#include "scenes/grid/floor_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/scenes/fixtures.h"

namespace zsn::scenes {
namespace {

TEST(FloorGrid, RoomsWallsAndDoors) {
  const Layout l = testing::TwoRooms();
  const FloorGrid g = FloorGrid::Rasterize(l, {.cell = 0.05, .margin = 0.5, .furniture = true});
  const GridSpec& s = g.spec();
  EXPECT_NEAR(s.origin.x(), -0.5, 1e-12);
  EXPECT_EQ(s.cols, 180);  // (8 + 1) / 0.05
  EXPECT_EQ(s.rows, 80);
  auto at = [&](double x, double y) { return s.ToCell({x, y}); };
  EXPECT_EQ(g.room().at<int>(at(2.0, 0.5)), 0);
  EXPECT_EQ(g.room().at<int>(at(6.0, 2.5)), 1);
  EXPECT_EQ(g.room().at<int>(at(-0.3, 1.0)), -1);
  // The partition wall is blocked except at the door (y in 1..2).
  EXPECT_TRUE(g.wall().at<uint8_t>(at(4.0, 0.5)));
  EXPECT_FALSE(g.free().at<uint8_t>(at(4.0, 0.5)));
  EXPECT_TRUE(g.free().at<uint8_t>(at(4.0, 1.5)));
  // The bed (0.1..2.1 x 0.7..2.3) blocks, the floor beside it does not.
  EXPECT_FALSE(g.free().at<uint8_t>(at(1.0, 1.5)));
  EXPECT_TRUE(g.free().at<uint8_t>(at(3.0, 1.5)));
  // Outside the exterior door only the wall gap is floor.
  EXPECT_TRUE(g.free().at<uint8_t>(at(6.5, 0.0)));
  EXPECT_FALSE(g.free().at<uint8_t>(at(6.5, -0.2)));
}

TEST(FloorGrid, NavigableKeepsTheRadiusFromWalls) {
  const FloorGrid g = FloorGrid::Rasterize(testing::TwoRooms());
  const cv::Mat nav = g.Navigable(0.18);
  const GridSpec& s = g.spec();
  // The south wall's inner face is at y = 0.05: a centre at y = 0.2 is 0.15 away.
  EXPECT_FALSE(nav.at<uint8_t>(s.ToCell({6.0, 0.2})));
  EXPECT_TRUE(nav.at<uint8_t>(s.ToCell({6.0, 0.35})));
  // The 1 m door passes a 0.36 m robot.
  EXPECT_TRUE(nav.at<uint8_t>(s.ToCell({4.0, 1.5})));
  // A 0.6 m robot (radius 0.6, 1.2 wide) does not fit through it.
  const cv::Mat fat = g.Navigable(0.6);
  EXPECT_FALSE(fat.at<uint8_t>(s.ToCell({4.0, 1.5})));
}

TEST(FloorGrid, GeodesicMatchesHandComputedPaths) {
  // Open 3 x 3 grid: straight steps cost one cell, diagonals sqrt 2.
  cv::Mat open(3, 3, CV_8U, cv::Scalar(255));
  cv::Mat d = GeodesicDistances(open, {{0, 0}}, 0.5);
  EXPECT_FLOAT_EQ(d.at<float>(0, 2), 1.0f);
  EXPECT_NEAR(d.at<float>(2, 2), 2 * 0.5 * std::sqrt(2.0), 1e-6);
  // A wall down the middle column except the bottom: go round it, no corner cutting.
  cv::Mat walled(3, 3, CV_8U, cv::Scalar(255));
  walled.at<uint8_t>(0, 1) = 0;
  walled.at<uint8_t>(1, 1) = 0;
  d = GeodesicDistances(walled, {{0, 0}}, 1.0);
  // (0,0) -> (0,1) -> (1,2) diagonal? blocked corner at (1,1): must go (0,2) -> (1,2) -> (2,2)...
  EXPECT_FLOAT_EQ(d.at<float>(2, 0), 2.0f);   // row 2, col 0: straight down
  EXPECT_FLOAT_EQ(d.at<float>(2, 2), 4.0f);   // down 2, right 2, no diagonal past the wall end
  EXPECT_FLOAT_EQ(d.at<float>(0, 2), 6.0f);   // then up 2
  EXPECT_TRUE(std::isinf(GeodesicDistances(walled, {{1, 1}}, 1.0).at<float>(0, 0)));
}

TEST(FloorGrid, GeodesicInAnOpenRoomIsCloseToEuclidean) {
  cv::Mat open(200, 200, CV_8U, cv::Scalar(255));
  const cv::Mat d = GeodesicDistances(open, {{0, 0}}, 0.05);
  // 8-connected paths overestimate by at most 8.3% (at 22.5 degrees).
  for (auto [x, y] : {std::pair{199, 0}, {199, 199}, {199, 80}, {120, 199}}) {
    const double euclid = 0.05 * std::hypot(x, y);
    EXPECT_GE(d.at<float>(y, x), euclid - 1e-4);
    EXPECT_LE(d.at<float>(y, x), euclid * 1.083);
  }
}

TEST(FloorGrid, ReachabilityOnGridAndThroughDoors) {
  Layout l = testing::TwoRooms();
  EXPECT_TRUE(CheckReachability(l, FloorGrid::Rasterize(l), 0.18).unreachable_rooms.empty());
  EXPECT_TRUE(RoomsUnreachableThroughDoors(l).empty());
  // Without the inner door the bedroom is cut off both ways.
  l.doors.erase(l.doors.begin());
  l.exterior_door = 0;
  const Reachability r = CheckReachability(l, FloorGrid::Rasterize(l), 0.18);
  ASSERT_EQ(r.unreachable_rooms.size(), 1u);
  EXPECT_EQ(r.unreachable_rooms[0], 0);
  EXPECT_EQ(RoomsUnreachableThroughDoors(l), std::vector<int>{0});
}

// Grids were sized from coordinates with no cap: a house 10 km across asked
// for gigabytes. Now a named error before any memory is taken.
TEST(FloorGrid, AHouseTooLargeForAGridIsAnError) {
  Layout l = testing::TwoRooms();
  for (Vec2& p : l.rooms[0].polygon) p *= 2000.0;
  try {
    FloorGrid::Rasterize(l);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 500 m a side"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace zsn::scenes
