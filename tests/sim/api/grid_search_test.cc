#include "sim/api/grid_search.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace zsn::api
