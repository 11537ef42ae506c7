#include "agent/planning/grid_planner.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "tests/agent/planning/fixtures.h"

namespace zsn::agent {
namespace {

using testing::Clear;
using testing::Walled;

TEST(GridPlanner, GoesAroundTheWallOnAShortPulledPath) {
  const cv::Mat m = Walled();
  const GridPlanner p(m, cv::Mat(), {0, 0}, {2.0, 1.0});
  const PlanResult r = p.PathTo({8.0, 1.0});
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_LT((r.path.front() - Eigen::Vector2d(2.0, 1.0)).norm(), 1e-9);
  EXPECT_LT((r.path.back() - Eigen::Vector2d(8.05, 1.05)).norm(), 1e-9);  // the goal cell's centre
  for (size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(Clear(m, r.path[i - 1], r.path[i])) << i;
  // The shortest way touches the wall's end (5, 4.5): 2 * hypot(3, 3.5) = 9.22 m;
  // pulled segments of at most 2 m keep it within a few per cent of that.
  EXPECT_GE(r.length, 9.2);
  EXPECT_LE(r.length, 9.22 * 1.05);
  bool over_the_top = false;
  for (const auto& q : r.path) over_the_top |= q.y() > 4.5;
  EXPECT_TRUE(over_the_top);
  for (size_t i = 1; i < r.path.size(); ++i) EXPECT_LE((r.path[i] - r.path[i - 1]).norm(), 2.0 + 0.15);
}

TEST(GridPlanner, ClearanceWeightKeepsToTheMiddleOfAPassage) {
  // A 1.2 m wide corridor 6 m long: with the clearance weight the path runs
  // down its middle (y = 0.6 m +- a cell), without it it may hug a side.
  cv::Mat free(12, 60, CV_8U, cv::Scalar(255));
  cv::Mat not_obstacle;
  cv::copyMakeBorder(free, not_obstacle, 1, 1, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat dist;
  cv::distanceTransform(not_obstacle, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  dist = dist.rowRange(1, 13).clone();
  GridPlannerConfig c;
  const cv::Mat w = ClearanceWeight(dist, c);
  EXPECT_FLOAT_EQ(w.at<float>(0, 30), 1.0f + static_cast<float>(c.clearance_cost) * 1.0f);  // 1 cell: inside the radius
  EXPECT_FLOAT_EQ(w.at<float>(6, 30), 1.0f);  // 6 cells = 0.6 m from the walls: beyond radius + range
  const GridPlanner p(free, w, {0, 0}, {0.45, 0.15});
  const PlanResult r = p.PathTo({5.85, 0.15});
  ASSERT_TRUE(r.ok);
  double middle_y = 0.0;
  int inner = 0;
  for (size_t i = 1; i + 1 < r.path.size(); ++i, ++inner) middle_y += r.path[i].y();
  ASSERT_GT(inner, 0);
  EXPECT_GT(middle_y / inner, 0.35);  // pulled away from the wall at y = 0
}

TEST(GridPlanner, FailuresAreStatuses) {
  cv::Mat m = Walled();
  m(cv::Rect(48, 0, 4, 60)).setTo(0);  // the wall now closes the gap
  const GridPlanner p(m, cv::Mat(), {0, 0}, {2.0, 1.0});
  const PlanResult shut = p.PathTo({8.0, 1.0});
  EXPECT_FALSE(shut.ok);
  EXPECT_EQ(shut.reason, "the goal is not reachable on the map");
  const GridPlanner q(m, cv::Mat(), {0, 0}, {5.0, 1.0});
  EXPECT_FALSE(q.start_ok());
  EXPECT_EQ(q.PathTo({8.0, 1.0}).reason, "the start is not traversable on the map");
  GridPlannerConfig capped;
  capped.max_settled = 50;
  const GridPlanner z(Walled(), cv::Mat(), {0, 0}, {2.0, 1.0}, capped);
  EXPECT_EQ(z.PathTo({8.0, 1.0}).reason, "no path found within the work cap");
}

// A 48 m map (as the agent's) of which only a 20 m x 20 m house is traversable:
// five 3.6 m strips joined by 0.4 m gaps at alternate ends, so the way from the
// first strip to the last winds about 80 m.
TEST(GridPlanner, FindsLongWindingPathsOnABigMostlyUnknownMap) {
  cv::Mat m = cv::Mat::zeros(480, 480, CV_8U);
  for (int strip = 0; strip < 5; ++strip) {
    const int y0 = 100 + strip * 40;
    m(cv::Rect(100, y0, 200, 36)).setTo(255);
    if (strip < 4) m(cv::Rect(strip % 2 == 0 ? 290 : 100, y0 + 36, 4, 4)).setTo(255);
  }
  const GridPlanner p(m, cv::Mat(), {0, 0}, {12.0, 12.0});
  const PlanResult r = p.PathTo({12.0, 27.8});
  ASSERT_TRUE(r.ok) << r.reason;
  for (size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(Clear(m, r.path[i - 1], r.path[i]));
  EXPECT_GT(r.length, 4 * 18.0);
  EXPECT_LT(r.length, 4 * 19.0 + 4 * 4.0);
  // The same inputs, the same path.
  const PlanResult again = GridPlanner(m, cv::Mat(), {0, 0}, {12.0, 12.0}).PathTo({12.0, 27.8});
  ASSERT_EQ(again.path.size(), r.path.size());
  for (size_t i = 0; i < r.path.size(); ++i) EXPECT_EQ(again.path[i], r.path[i]);
}

}  // namespace
}  // namespace zsn::agent
