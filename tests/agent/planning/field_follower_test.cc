#include "agent/planning/field_follower.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/grid_search.h"
#include "tests/agent/planning/fixtures.h"

namespace zsn::agent {
namespace {

using testing::Apply;

Eigen::Vector2d Centre(const cv::Point& c) { return {(c.x + 0.5) * 0.1, (c.y + 0.5) * 0.1}; }

struct Walk {
  int forward = 0, turns = 0;
  api::Pose end;
  bool reached = false;
};

Walk Follow(const cv::Mat& free, const cv::Point& goal, api::Pose start, int max_steps = 200) {
  FieldFollower f;
  f.SetField(api::WeightedDistances(free, {goal}, 0.1).cost, free, {0, 0}, Centre(goal));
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
  f.SetField(api::WeightedDistances(open, {{30, 50}}, 0.1).cost, open, {0, 0}, Centre({30, 50}));  // straight up (+y) from (3, 1)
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
  f.SetField(api::WeightedDistances(open, {{50, 30}}, 0.1).cost, open, {0, 0}, Centre({50, 30}));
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

// The field is weighted (three times a cell's length by a wall): a goal cell
// by a wall costs 0.3 m from the next cell, above the tolerance of 0.2 m, so
// a robot standing next to it found no heading nearer and turned to and fro
// on the spot (the whole of one procgen-val episode, 460 steps). Standing
// within the tolerance of the goal's point it is reached; one step away it is not.
TEST(FieldFollower, StandingAtAGoalByAWallReachesIt) {
  const cv::Mat open(60, 60, CV_8U, cv::Scalar(255));
  const cv::Mat by_a_wall(60, 60, CV_32F, cv::Scalar(3.0f));
  FieldFollower f;
  f.SetField(api::WeightedDistances(open, {{50, 30}}, 0.1, by_a_wall).cost, open, {0, 0}, Centre({50, 30}));
  const api::Pose next_cell{4.95, 3.05, M_PI / 2};  // 0.1 m from the goal's point, on a cell costing 0.3
  EXPECT_GT(f.CostAt({next_cell.x, next_cell.y}), 0.2);
  EXPECT_FALSE(f.Next(next_cell, false).has_value());
  EXPECT_TRUE(f.Next({4.75, 3.05, M_PI / 2}, false).has_value());
}

// A bump within a step of the goal ends the path: the goal is as near as the
// robot gets (pressing on, it slides to and fro along what the map does not
// show). Further away a bump does not.
TEST(FieldFollower, ABumpWithinAStepOfTheGoalReachesIt) {
  const cv::Mat open(60, 60, CV_8U, cv::Scalar(255));
  FieldFollower f;
  f.SetField(api::WeightedDistances(open, {{50, 30}}, 0.1).cost, open, {0, 0}, Centre({50, 30}));
  const api::Pose near{4.75, 3.05, M_PI / 2};  // 0.3 m from the goal's point, facing away
  EXPECT_TRUE(f.Next(near, false).has_value());
  EXPECT_FALSE(f.Next(near, true).has_value());
  const api::Pose far{4.35, 3.05, 0.0};
  EXPECT_EQ(f.Next(far, true), api::Action::kMoveForward);
}
}  // namespace
}  // namespace zsn::agent
