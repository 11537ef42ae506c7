#include "agent/planning/field_follower.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/api/grid_search.h"
#include "tests/agent/planning/fixtures.h"

namespace zsn::agent {
namespace {

using testing::Apply;

struct Walk {
  int forward = 0, turns = 0;
  api::Pose end;
  bool reached = false;
};

Walk Follow(const cv::Mat& free, const cv::Point& goal, api::Pose start, int max_steps = 200) {
  FieldFollower f;
  f.SetField(api::WeightedDistances(free, {goal}, 0.1).cost, free, {0, 0});
  Walk w;
  api::Pose p = start;
  for (int i = 0; i < max_steps; ++i) {
    const std::optional<api::Action> a = f.Next(p, false);
    if (!a) {
      w.reached = true;
      break;
    }
    w.forward += *a == api::Action::kMoveForward;
    w.turns += *a != api::Action::kMoveForward;
    p = Apply(p, *a);
    EXPECT_TRUE(free.at<uint8_t>(static_cast<int>(p.y / 0.1), static_cast<int>(p.x / 0.1))) << "left the map at step " << i;
  }
  w.end = p;
  return w;
}

// A goal 5.4 m away at 22 degrees off the heading, in the open: a waypoint
// follower turning whenever the bearing is off by more than 15 degrees
// zigzags (forward, turn, forward, turn back, ...); the field follower turns
// at most a few times and walks nearly straight.
TEST(FieldFollower, FewTurnsToAGoalOffTheHeading) {
  const cv::Mat open(60, 100, CV_8U, cv::Scalar(255));
  const Walk w = Follow(open, {65, 35}, {1.5, 1.5, 0.0});
  ASSERT_TRUE(w.reached);
  EXPECT_LE(w.turns, 3);
  EXPECT_LE(w.forward, 26);  // 5.4 m is 22 steps in a straight line
  EXPECT_LT(std::hypot(w.end.x - 6.55, w.end.y - 3.55), 0.35);
}

TEST(FieldFollower, TurnsTheShortWayRound) {
  const cv::Mat open(60, 60, CV_8U, cv::Scalar(255));
  FieldFollower f;
  f.SetField(api::WeightedDistances(open, {{30, 50}}, 0.1).cost, open, {0, 0});  // straight up (+y) from (3, 1)
  EXPECT_EQ(f.Next({3.05, 1.05, 0.0}, false), api::Action::kTurnLeft);    // facing +x: a quarter turn left
  EXPECT_EQ(f.Next({3.05, 1.05, M_PI}, false), api::Action::kTurnRight);  // facing -x: a quarter turn right
  EXPECT_EQ(f.Next({3.05, 1.05, M_PI / 2}, false), api::Action::kMoveForward);
}

// Round a wall through a 1 m gap: it reaches the goal without leaving the
// passable cells, and without swinging left and right on the spot.
TEST(FieldFollower, GoesThroughTheGap) {
  cv::Mat m(60, 100, CV_8U, cv::Scalar(255));
  m(cv::Rect(48, 0, 4, 45)).setTo(0);
  const Walk w = Follow(m, {80, 10}, {2.0, 1.0, 0.0});
  ASSERT_TRUE(w.reached);
  EXPECT_LE(w.turns, 12);  // about 50 degrees up, 110 down, 60 back: 8 turns at best
  EXPECT_LE(w.forward + w.turns, 60);
}

TEST(FieldFollower, CollisionsStartARecovery) {
  const cv::Mat open(60, 60, CV_8U, cv::Scalar(255));
  FieldFollower f;
  f.SetField(api::WeightedDistances(open, {{50, 30}}, 0.1).cost, open, {0, 0});
  const api::Pose p{1.05, 3.05, 0.0};
  EXPECT_EQ(f.Next(p, true), api::Action::kMoveForward);
  EXPECT_TRUE(f.needs_replan());
  EXPECT_EQ(f.Next(p, true), api::Action::kMoveForward);
  // The third in a row: a quarter turn (three turns) and a step.
  EXPECT_EQ(f.Next(p, true), api::Action::kTurnLeft);
  EXPECT_EQ(f.recoveries(), 1);
  EXPECT_EQ(f.Next(p, false), api::Action::kTurnLeft);
  EXPECT_EQ(f.Next(p, false), api::Action::kTurnLeft);
  EXPECT_EQ(f.Next(p, false), api::Action::kMoveForward);
}

}  // namespace
}  // namespace zsn::agent
