#include "core/grid_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace zsn::api {
namespace {

TEST(GeodesicDistances, StraightAndDiagonalSteps) {
  const cv::Mat open(5, 5, CV_8U, cv::Scalar(255));
  const cv::Mat d = GeodesicDistances(open, {{0, 0}}, 0.5);
  EXPECT_FLOAT_EQ(d.at<float>(0, 4), 2.0f);                                 // four straight steps
  EXPECT_NEAR(d.at<float>(4, 4), 4 * 0.5 * std::sqrt(2.0), 1e-5);          // four diagonal steps
  EXPECT_NEAR(d.at<float>(4, 2), 2 * 0.5 * std::sqrt(2.0) + 2 * 0.5, 1e-5);  // two of each
}

TEST(GeodesicDistances, NoCornerCutting) {
  // . #
  // # .   the two free cells touch only at a corner: not joined.
  cv::Mat m = (cv::Mat_<uint8_t>(2, 2) << 255, 0, 0, 255);
  EXPECT_TRUE(std::isinf(GeodesicDistances(m, {{0, 0}}, 1.0).at<float>(1, 1)));
}

TEST(WeightedDistances, AvoidsExpensiveCellsAndReadsThePathBack) {
  // A 3x5 room; the middle row costs 10 per step except at its ends: the
  // cheapest way from (0,1) to (4,1) is round by the top or bottom row.
  const cv::Mat open(3, 5, CV_8U, cv::Scalar(255));
  cv::Mat w(3, 5, CV_32F, cv::Scalar(1.0f));
  for (int x = 1; x <= 3; ++x) w.at<float>(1, x) = 10.0f;
  const DistanceField f = WeightedDistances(open, {{0, 1}}, 1.0, w);
  // Diagonal up, two straight, diagonal down: 2*sqrt(2) + 2.
  EXPECT_NEAR(f.cost.at<float>(1, 4), 2 * std::sqrt(2.0) + 2, 1e-5);
  const std::vector<cv::Point> path = f.PathTo({4, 1});
  ASSERT_EQ(path.size(), 5u);
  EXPECT_EQ(path.front(), cv::Point(0, 1));
  EXPECT_EQ(path.back(), cv::Point(4, 1));
  for (size_t i = 1; i + 1 < path.size(); ++i) EXPECT_NE(path[i].y, 1) << i;
}

TEST(WeightedDistances, WorkCapStopsTheSearch) {
  const cv::Mat open(50, 50, CV_8U, cv::Scalar(255));
  const DistanceField f = WeightedDistances(open, {{0, 0}}, 1.0, cv::Mat(), 100);
  EXPECT_TRUE(f.capped);
  EXPECT_EQ(f.settled, 100u);
  EXPECT_FALSE(f.Reached({49, 49}));
  EXPECT_TRUE(f.PathTo({49, 49}).empty());
  const DistanceField all = WeightedDistances(open, {{0, 0}}, 1.0);
  EXPECT_FALSE(all.capped);
  EXPECT_EQ(all.settled, 2500u);
}

TEST(NearestPassable, FindsTheClosestCellWithinTheRadius) {
  cv::Mat m(7, 7, CV_8U, cv::Scalar(0));
  m.at<uint8_t>(3, 6) = 255;  // 3 cells right of the centre
  m.at<uint8_t>(0, 0) = 255;  // 4.2 cells away
  EXPECT_EQ(NearestPassable(m, {3, 3}, 3), std::optional<cv::Point>(cv::Point(6, 3)));
  EXPECT_FALSE(NearestPassable(m, {3, 3}, 2).has_value());
  m.at<uint8_t>(3, 3) = 255;
  EXPECT_EQ(NearestPassable(m, {3, 3}, 0), std::optional<cv::Point>(cv::Point(3, 3)));
}

TEST(LineOfSight, BlockedCellsAndCorners) {
  cv::Mat m(5, 5, CV_8U, cv::Scalar(255));
  EXPECT_TRUE(LineOfSight(m, {0, 0}, {4, 4}));
  EXPECT_TRUE(LineOfSight(m, {0, 2}, {4, 3}));
  m.at<uint8_t>(2, 2) = 0;
  EXPECT_FALSE(LineOfSight(m, {0, 0}, {4, 4}));  // through the blocked centre
  EXPECT_FALSE(LineOfSight(m, {0, 2}, {4, 2}));
  EXPECT_TRUE(LineOfSight(m, {0, 0}, {4, 0}));
  // A diagonal past one blocked corner cell: (1,1)->(2,2) touches (2,1) and (1,2) at a corner.
  cv::Mat c(3, 3, CV_8U, cv::Scalar(255));
  c.at<uint8_t>(1, 2) = 0;
  EXPECT_FALSE(LineOfSight(c, {1, 1}, {2, 2}));
  EXPECT_TRUE(LineOfSight(c, {0, 0}, {1, 1}));
  // A shallow line through cells it really crosses: (0,0)->(4,1) crosses (2,0) or (2,1).
  cv::Mat s(2, 5, CV_8U, cv::Scalar(255));
  s.at<uint8_t>(0, 2) = 0;
  s.at<uint8_t>(1, 2) = 0;
  EXPECT_FALSE(LineOfSight(s, {0, 0}, {4, 1}));
}


// Open floor, one source in the middle: at every heading (each degree) a cell
// 180 cells (9 m at 5 cm) away has its straight-line length, where the
// 8-connected search is up to 8.2% long (at 22.5 degrees).
TEST(AnyAngleDistances, StraightRunsAtEveryHeading) {
  const cv::Mat mask(401, 401, CV_8U, cv::Scalar(255));
  const double cell = 0.05;
  const cv::Mat d = AnyAngleDistances(mask, {{200, 200}}, cell);
  const cv::Mat octile = GeodesicDistances(mask, {{200, 200}}, cell);
  double worst = 0.0, worst_octile = 0.0;
  for (int deg = 0; deg < 360; ++deg) {
    const double a = deg * M_PI / 180.0;
    const cv::Point p(200 + static_cast<int>(std::lround(180.0 * std::cos(a))),
                      200 + static_cast<int>(std::lround(180.0 * std::sin(a))));
    const double exact = cell * std::hypot(p.x - 200.0, p.y - 200.0);
    worst = std::max(worst, std::abs(d.at<float>(p) - exact) / exact);
    worst_octile = std::max(worst_octile, std::abs(octile.at<float>(p) - exact) / exact);
  }
  EXPECT_LT(worst, 1e-5);  // float rounding only
  EXPECT_GT(worst_octile, 0.07);
  EXPECT_FLOAT_EQ(d.at<float>(200, 200), 0.0f);
}

// A wall one cell thick (column 200, rows 0-239) between a source at (120,
// 120) and a cell at (280, 120): the shortest path bends round the wall's end,
// the corners (199.5, 239.5) and (200.5, 239.5) of the blocked cells.
TEST(AnyAngleDistances, AroundOneCorner) {
  cv::Mat mask(401, 401, CV_8U, cv::Scalar(255));
  mask(cv::Rect(200, 0, 1, 240)).setTo(0);
  const double cell = 0.05;
  const cv::Mat d = AnyAngleDistances(mask, {{120, 120}}, cell);
  const double exact = cell * (std::hypot(79.5, 119.5) + 1.0 + std::hypot(79.5, 119.5));
  EXPECT_NEAR(d.at<float>(120, 280), exact, 0.01 * exact);
  EXPECT_GE(d.at<float>(120, 280), exact - 1e-4);  // never shorter than the true path
  const double octile = GeodesicDistances(mask, {{120, 120}}, cell).at<float>(120, 280);
  EXPECT_GT(octile, 1.03 * exact);
}

// Two rooms, a wall five cells thick (columns 198-202) with a door of rows
// 150-170: from (100, 50) to (300, 60) the path passes the door's lower jamb,
// (197.5, 149.5) then (202.5, 149.5).
TEST(AnyAngleDistances, ThroughADoor) {
  cv::Mat mask(301, 401, CV_8U, cv::Scalar(255));
  mask(cv::Rect(198, 0, 5, 301)).setTo(0);
  mask(cv::Rect(198, 150, 5, 21)).setTo(255);
  const double cell = 0.05;
  const cv::Mat d = AnyAngleDistances(mask, {{100, 50}}, cell);
  const double exact = cell * (std::hypot(97.5, 99.5) + 5.0 + std::hypot(97.5, 89.5));
  EXPECT_NEAR(d.at<float>(60, 300), exact, 0.01 * exact);
  EXPECT_GE(d.at<float>(60, 300), exact - 1e-4);
}

// Several sources: the nearest one's straight line; a closed-off cell: +inf;
// the corner rule of the 8-connected search (no diagonal between two blocked cells).
TEST(AnyAngleDistances, NearestSourceUnreachableAndCorners) {
  cv::Mat mask(50, 50, CV_8U, cv::Scalar(255));
  mask(cv::Rect(40, 40, 10, 1)).setTo(0);
  mask(cv::Rect(40, 40, 1, 10)).setTo(0);  // (41..49, 41..49) walled off
  const cv::Mat d = AnyAngleDistances(mask, {{0, 0}, {30, 0}}, 1.0);
  EXPECT_FLOAT_EQ(d.at<float>(10, 10), static_cast<float>(std::hypot(10.0, 10.0)));
  EXPECT_FLOAT_EQ(d.at<float>(20, 30), 20.0f);
  EXPECT_TRUE(std::isinf(d.at<float>(45, 45)));
  cv::Mat diagonal(2, 2, CV_8U, cv::Scalar(255));
  diagonal.at<uint8_t>(0, 1) = 0;
  diagonal.at<uint8_t>(1, 0) = 0;
  EXPECT_TRUE(std::isinf(AnyAngleDistances(diagonal, {{0, 0}}, 1.0).at<float>(1, 1)));
}

}  // namespace
}  // namespace zsn::api
