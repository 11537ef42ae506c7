#include "agent/planning/path_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/agent/planning/fixtures.h"

namespace zsn::agent {
namespace {

using testing::Clear;
using testing::Walled;

TEST(PathPlanner, GoesAroundTheWall) {
  const cv::Mat m = Walled();
  const PlanResult r = PlanPath(m, {0, 0}, {2.0, 1.0}, {8.0, 1.0}, 7);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_LT((r.path.front() - Eigen::Vector2d(2.0, 1.0)).norm(), 1e-9);
  EXPECT_LT((r.path.back() - Eigen::Vector2d(8.0, 1.0)).norm(), 0.06);
  for (size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(Clear(m, r.path[i - 1], r.path[i]));
  // The shortest way touches the wall's end (5, 4.5): 2 * hypot(3, 3.5) = 9.22 m.
  EXPECT_GE(r.length, 9.2);
  EXPECT_LE(r.length, 9.22 * 1.25);
  bool over_the_top = false;
  for (const auto& p : r.path) over_the_top |= p.y() > 4.5;
  EXPECT_TRUE(over_the_top);
}

TEST(PathPlanner, SameSeedSamePath) {
  const cv::Mat m = Walled();
  const PlanResult a = PlanPath(m, {0, 0}, {2.0, 1.0}, {8.0, 1.0}, 3);
  const PlanResult b = PlanPath(m, {0, 0}, {2.0, 1.0}, {8.0, 1.0}, 3);
  ASSERT_TRUE(a.ok && b.ok);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]);
}

TEST(PathPlanner, FailuresAreStatuses) {
  cv::Mat m = Walled();
  m.colRange(48, 52).setTo(0);  // the wall now closes the gap
  const PlanResult shut = PlanPath(m, {0, 0}, {2.0, 1.0}, {8.0, 1.0}, 1, {.max_iterations = 3000});
  EXPECT_FALSE(shut.ok);
  EXPECT_NE(shut.reason.find("no path"), std::string::npos);
  const PlanResult blocked = PlanPath(m, {0, 0}, {5.0, 1.0}, {8.0, 1.0}, 1);
  EXPECT_FALSE(blocked.ok);
  EXPECT_EQ(blocked.reason, "the start is not traversable on the map");
}

// A 48 m map (as the agent's) of which only a 20 m x 20 m house is traversable:
// five 3.6 m strips joined by 0.4 m gaps at alternate ends, so the way from the
// first strip to the last winds about 80 m.
cv::Mat Serpentine() {
  cv::Mat m = cv::Mat::zeros(480, 480, CV_8U);
  for (int strip = 0; strip < 5; ++strip) {
    const int y0 = 100 + strip * 40;
    m(cv::Rect(100, y0, 200, 36)).setTo(255);
    if (strip < 4) {
      const int gap_x = strip % 2 == 0 ? 290 : 100;  // east, then west, ...
      m(cv::Rect(gap_x, y0 + 36, 4, 4)).setTo(255);
    }
  }
  return m;
}

TEST(PathPlanner, FindsLongWindingPathsOnABigMostlyUnknownMap) {
  const cv::Mat m = Serpentine();
  const Eigen::Vector2d start(12.0, 12.0), goal(12.0, 27.8);  // first strip west, last strip west
  PlannerConfig config;  // only the iteration cap ends a search
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const PlanResult r = PlanPath(m, {0, 0}, start, goal, seed, config);
    ASSERT_TRUE(r.ok) << "seed " << seed << ": " << r.reason;
    for (size_t i = 1; i < r.path.size(); ++i) EXPECT_TRUE(Clear(m, r.path[i - 1], r.path[i]));
    EXPECT_GT(r.length, 4 * 18.0);  // at least the four strip crossings
  }
}

}  // namespace
}  // namespace zsn::agent
