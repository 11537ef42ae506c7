#include "agent/mapping/frontiers.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace zsn::agent {
namespace {

// A hand-made map: 0.1 m cells, origin at (0, 0), everything unknown.
MapFrame Blank(int size = 80) {
  MapFrame f;
  f.grid = cv::Mat(size, size, CV_8U, cv::Scalar(static_cast<int>(Cell::kUnknown)));
  f.origin = Eigen::Vector2d(0, 0);
  f.resolution = 0.1;
  return f;
}

void Fill(MapFrame& f, cv::Rect r, Cell c) { f.grid(r).setTo(static_cast<int>(c)); }

api::Pose At(const MapFrame& f, int cx, int cy) {
  const Eigen::Vector2d p = f.Center({cx, cy});
  return {p.x(), p.y(), 0.0};
}

TEST(Frontiers, CorridorFrontierAtTheHandComputedDistance) {
  // A free corridor 1 m wide (cells y 30..39) from x 10 to x 49, walled above
  // and below, open into unknown at its east end.
  MapFrame f = Blank();
  Fill(f, {10, 28, 40, 2}, Cell::kObstacle);
  Fill(f, {10, 40, 40, 2}, Cell::kObstacle);
  Fill(f, {10, 30, 40, 10}, Cell::kFree);
  Fill(f, {8, 28, 2, 14}, Cell::kObstacle);  // closed at the west end
  const auto frontiers = FindFrontiers(f, At(f, 14, 34));
  ASSERT_EQ(frontiers.size(), 1u);
  const Frontier& fr = frontiers[0];
  // The frontier is the corridor's last column of free cells next to the unknown.
  EXPECT_EQ(fr.size(), 10u);
  for (const cv::Point& c : fr.cells) EXPECT_EQ(c.x, 49);
  // Its waypoint lies on the corridor's centre line near the open end; the
  // path runs straight along the corridor: (waypoint x - 14) cells.
  EXPECT_NEAR(fr.waypoint.y(), 3.45, 0.11);
  EXPECT_NEAR(fr.path_length, (fr.waypoint_cell.x - 14) * 0.1, 1e-4);
  EXPECT_GE(fr.waypoint_cell.x, 46);
}

TEST(Frontiers, StartsFromTheTraversableCellNearestTheRobot) {
  // The robot stands pressed against an obstacle (its own cell is free but
  // not traversable) in room A; room B, far away and first in raster order,
  // is disconnected from A. Both border unknown space.
  MapFrame f = Blank();
  Fill(f, {2, 2, 12, 12}, Cell::kFree);    // room B
  Fill(f, {40, 40, 20, 20}, Cell::kFree);  // room A
  Fill(f, {44, 44, 2, 2}, Cell::kObstacle);
  const api::Pose robot = At(f, 46, 45);  // right next to the obstacle
  ASSERT_FALSE(Traversable(f.grid, f.resolution, 0.18).at<uint8_t>(45, 46));
  const auto frontiers = FindFrontiers(f, robot);
  ASSERT_FALSE(frontiers.empty());
  for (const Frontier& fr : frontiers) {
    // Only room A's frontiers are reachable, at a real distance from the robot.
    EXPECT_GE(fr.waypoint_cell.x, 40);
    EXPECT_GE(fr.waypoint_cell.y, 40);
    EXPECT_GT(fr.path_length, 0.3);
  }
}

TEST(Frontiers, NearestFirstAndSmallSegmentsLeftOut) {
  MapFrame f = Blank();
  Fill(f, {20, 20, 30, 30}, Cell::kFree);
  Fill(f, {18, 18, 34, 2}, Cell::kObstacle);  // walls on three sides...
  Fill(f, {18, 50, 34, 2}, Cell::kObstacle);
  Fill(f, {18, 18, 2, 34}, Cell::kObstacle);
  Fill(f, {50, 18, 2, 34}, Cell::kObstacle);
  Fill(f, {50, 40, 2, 6}, Cell::kUnknown);   // ...an opening 0.6 m wide in the east wall
  Fill(f, {18, 30, 2, 3}, Cell::kUnknown);   // and a 0.3 m gap in the west wall: under min_cells
  const auto frontiers = FindFrontiers(f, At(f, 45, 43));
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_EQ(frontiers[0].size(), 6u);
  EXPECT_GE(frontiers[0].waypoint_cell.x, 44);

  // With a second opening nearer to the robot, that one comes first.
  Fill(f, {30, 50, 6, 2}, Cell::kUnknown);  // south wall (y = 50), near x 30..35
  const auto two = FindFrontiers(f, At(f, 33, 45));
  ASSERT_EQ(two.size(), 2u);
  EXPECT_LT(two[0].path_length, two[1].path_length);
  EXPECT_GE(two[0].waypoint_cell.y, 44);
  EXPECT_LE(std::abs(two[0].waypoint_cell.x - 33), 3);
}

TEST(Frontiers, TheTrailCrossesPinchesTheClearanceRuleCloses) {
  // Two rooms joined by a gap 0.2 m wide on the map (too narrow with the
  // clearance rule); only the east room borders unknown space.
  MapFrame f = Blank();
  Fill(f, {0, 0, 80, 80}, Cell::kObstacle);
  Fill(f, {10, 10, 20, 30}, Cell::kFree);  // west room, x 10..29
  Fill(f, {33, 10, 20, 30}, Cell::kFree);  // east room, x 33..52
  Fill(f, {30, 20, 3, 2}, Cell::kFree);    // the pinch, y 20..21
  Fill(f, {53, 20, 3, 8}, Cell::kUnknown); // east room's open side
  const api::Pose robot = At(f, 15, 21);
  EXPECT_TRUE(FindFrontiers(f, robot).empty());
  // The robot came through the pinch: its trail joins the rooms.
  f.trail = cv::Mat::zeros(f.grid.size(), CV_8U);
  cv::line(f.trail, {15, 21}, {40, 21}, cv::Scalar(255));
  const auto frontiers = FindFrontiers(f, robot);
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_GT(frontiers[0].path_length, 3.5);
  // An obstacle on the trail (a bump there later) still blocks it.
  f.grid.at<uint8_t>(21, 31) = static_cast<uint8_t>(Cell::kObstacle);
  EXPECT_TRUE(FindFrontiers(f, robot).empty());
}

TEST(Frontiers, NothingUnknownMeansNoFrontiers) {
  MapFrame f = Blank(40);
  Fill(f, {0, 0, 40, 40}, Cell::kObstacle);
  Fill(f, {5, 5, 30, 30}, Cell::kFree);
  EXPECT_TRUE(FindFrontiers(f, At(f, 20, 20)).empty());
}

}  // namespace
}  // namespace zsn::agent
