#include "agent/planning/path_follower.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/agent/planning/fixtures.h"

namespace zsn::agent {
namespace {

using testing::Apply;

TEST(PathFollower, FollowsAnL) {
  PathFollower f;
  f.SetPath({{0, 0}, {2, 0}, {2, 2}});
  api::Pose p{0, 0, 0};
  int steps = 0;
  while (auto a = f.Next(p, false)) {
    p = Apply(p, *a);
    ASSERT_LT(++steps, 100);
  }
  EXPECT_LT(std::hypot(p.x - 2, p.y - 2), 0.15);
  // 4 m of path at 0.25 m a step, plus three turns for the corner.
  EXPECT_GE(steps, 16 + 3);
  EXPECT_LE(steps, 16 + 3 + 4);
}

TEST(PathFollower, TurnsTowardTheGoalFirst) {
  PathFollower f;
  f.SetPath({{0, 0}, {0, 3}});
  EXPECT_EQ(*f.Next({0, 0, 0}, false), api::Action::kTurnLeft);   // goal at +90 degrees
  EXPECT_EQ(*f.Next({0, 0, M_PI}, false), api::Action::kTurnRight);
  EXPECT_EQ(*f.Next({0, 0, M_PI / 2 + 0.1}, false), api::Action::kMoveForward);  // within 15 degrees
}

TEST(PathFollower, CollisionsAskForAReplanAndThreeStartARecovery) {
  PathFollower f;
  f.SetPath({{0, 0}, {3, 0}});
  f.Next({0, 0, 0}, true);
  EXPECT_TRUE(f.needs_replan());
  f.Next({0, 0, 0}, true);
  EXPECT_FALSE(f.recovering());
  EXPECT_EQ(*f.Next({0, 0, 0}, true), api::Action::kTurnLeft);  // the third: a quarter turn
  EXPECT_TRUE(f.recovering());
  EXPECT_EQ(*f.Next({0, 0, 0}, false), api::Action::kTurnLeft);
  EXPECT_EQ(*f.Next({0, 0, 0}, false), api::Action::kTurnLeft);
  EXPECT_EQ(*f.Next({0, 0, 0}, false), api::Action::kMoveForward);
  EXPECT_FALSE(f.recovering());
  f.SetPath({});
  EXPECT_FALSE(f.Next({0, 0, 0}, false).has_value());
}

}  // namespace
}  // namespace zsn::agent
