#include "agent/policies/navigation_loop.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "agent/policies/frontier_policy.h"
#include "core/error.h"
#include "sim/env/env.h"
#include "tests/scenes/fixtures.h"

namespace zsn::agent {
namespace {

// The two-room house: bedroom x 0..4 (a bed at (1.1, 1.5)), living room x 4..8,
// a 1 m door at y 1..2 between them.
std::shared_ptr<const sim::SceneModel> TwoRooms() {
  const scenes::Layout l = scenes::testing::TwoRooms();
  return sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
}

struct LoopRun {
  int steps = 0;
  std::string reason;
  api::Pose end;
  PolicyStats stats;
};

LoopRun Drive(const std::shared_ptr<const sim::SceneModel>& scene, Policy& policy, api::Pose start,
          api::ObjectCategory target, bool detect = true) {
  sim::EnvConfig ec;
  ec.detect = detect;
  sim::Env env(scene, ec);
  sim::Episode e;
  e.id = "t";
  e.start = start;
  e.target = target;
  api::Observation o = env.Reset(e, 1);
  Task task;
  task.target = target;
  task.seed = 3;
  policy.Reset(task, o);
  while (!env.done()) o = env.Step(policy.Act(o));
  return {env.steps(), policy.stop_reason(), o.pose, policy.stats()};
}

// A scripted detector drives the loop to a target the simulator never shows
// (its own detections are off): the loop believes what its detector says.
TEST(NavigationLoop, GoesToWhatAScriptedDetectorReports) {
  const auto scene = TwoRooms();
  const Eigen::Vector3d fake_toilet(7.0, 2.3, 0.4);  // in the living room; no toilet in the house
  auto detector = std::make_unique<ScriptedDetector>([&](int step) {
    std::vector<Detection> v;
    if (step < 3) {
      Detection d;
      d.category = api::ObjectCategory::kToilet;
      d.score = 0.9f;
      d.position = fake_toilet;
      v.push_back(d);
    }
    return v;
  });
  auto policy = MakeNavigationLoop(LoopConfig{}, MakeNearestFrontierSelector(), std::move(detector));
  const LoopRun r = Drive(scene, *policy, {5.0, 1.0, 0.0}, api::ObjectCategory::kToilet, /*detect=*/false);
  EXPECT_EQ(r.reason, "target reached");
  EXPECT_LT(std::hypot(r.end.x - fake_toilet.x(), r.end.y - fake_toilet.y()), 1.0);
  EXPECT_EQ(r.stats.target_first_seen_step, 0);
  EXPECT_LT(r.steps, 40);
  // Believed at its third detection (min_detections), stopped at it, and says so.
  ASSERT_EQ(r.stats.beliefs.size(), 1u);
  EXPECT_EQ(r.stats.beliefs[0].step, 2);
  EXPECT_TRUE(r.stats.stopped_at_target);
  EXPECT_LT((r.stats.stop_target - fake_toilet.head<2>()).norm(), 1e-9);
  EXPECT_FALSE(r.stats.approaching_at_end);
}

// A label the detector gives a spot now and then, among more of another
// label (a chair called a sofa), is no target: the loop goes to look, drops it
// once the other label outweighs it there, and never stops for it.
TEST(NavigationLoop, AConfusedLabelIsLookedAtAndDropped) {
  const auto scene = TwoRooms();
  const Eigen::Vector3d chair(7.0, 2.3, 0.4);
  auto detector = std::make_unique<ScriptedDetector>([&](int step) {
    std::vector<Detection> v;
    if (step < 60) {
      Detection d;
      d.category = step % 5 == 0 ? api::ObjectCategory::kSofa : api::ObjectCategory::kChair;
      d.score = 0.9f;
      d.position = chair;
      d.distance = 2.0;
      v.push_back(d);
    }
    return v;
  });
  auto policy = MakeNavigationLoop(LoopConfig{}, MakeNearestFrontierSelector(), std::move(detector));
  const LoopRun r = Drive(scene, *policy, {5.0, 1.0, 0.0}, api::ObjectCategory::kSofa, /*detect=*/false);
  EXPECT_NE(r.reason, "target reached");
  EXPECT_TRUE(r.stats.beliefs.empty());
  EXPECT_FALSE(r.stats.stopped_at_target);
  EXPECT_GE(r.stats.dropped_not_believed, 1);
  EXPECT_GE(r.stats.dropped_candidate_steps, 1);
}

// A detection at the depth sensor's far clamp (median depth 5 m: somewhere
// beyond) gives a direction, not a place: the loop may go that way but never
// stops there, however often it is seen.
TEST(NavigationLoop, NeverStopsAtADetectionAtTheFarClamp) {
  const auto scene = TwoRooms();
  const Eigen::Vector3d lead(7.0, 2.3, 0.4);
  auto detector = std::make_unique<ScriptedDetector>([&](int) {
    Detection d;
    d.category = api::ObjectCategory::kToilet;
    d.score = 0.9f;
    d.position = lead;
    d.distance = 5.0;  // SensorSpec's max_depth
    return std::vector<Detection>{d};
  });
  auto policy = MakeNavigationLoop(LoopConfig{}, MakeNearestFrontierSelector(), std::move(detector));
  const LoopRun r = Drive(scene, *policy, {5.0, 1.0, 0.0}, api::ObjectCategory::kToilet, /*detect=*/false);
  EXPECT_NE(r.reason, "target reached");
  EXPECT_TRUE(r.stats.beliefs.empty());
  EXPECT_GE(r.stats.dropped_not_believed, 1);  // approached as a lead, and dropped at it
}

// A scripted strategy drives the loop: it always picks the frontier with the
// most cells; the loop asks it when it plans, and counts the new goals.
TEST(NavigationLoop, AScriptedSelectorChoosesTheGoals) {
  const auto scene = TwoRooms();
  int asked = 0;
  auto selector = std::make_unique<ScriptedSelector>([&](const GoalContext& c) -> std::optional<size_t> {
    ++asked;
    EXPECT_FALSE(c.frontiers->empty());
    size_t best = 0;
    for (size_t i = 1; i < c.frontiers->size(); ++i) {
      if ((*c.frontiers)[i].size() > (*c.frontiers)[best].size()) best = i;
    }
    return best;
  });
  auto policy = MakeNavigationLoop(LoopConfig{}, std::move(selector));
  // No toilet in the house: it explores until nothing is left.
  const LoopRun r = Drive(scene, *policy, {6.5, 2.0, 0.0}, api::ObjectCategory::kToilet);
  EXPECT_NE(r.reason.find("frontier"), std::string::npos) << r.reason;
  EXPECT_LT(r.steps, 500);
  EXPECT_GT(asked, 0);
  EXPECT_GT(r.stats.frontiers_chosen, 0);
  EXPECT_LE(r.stats.frontiers_chosen, asked);
  EXPECT_GE(r.stats.look_around_steps, 12);  // the start's full turn
}

// The decisions telemetry: choices among two or more frontiers, and those
// unlike nearest-frontier's. Nearest-frontier itself is never unlike itself;
// a strategy taking the costliest candidate is, in some of them.
TEST(NavigationLoop, CountsTheDecisionsUnlikeNearestFrontiers) {
  const auto scene = TwoRooms();
  auto nearest = MakeNavigationLoop(LoopConfig{}, MakeNearestFrontierSelector());
  const LoopRun n = Drive(scene, *nearest, {6.5, 2.0, 0.0}, api::ObjectCategory::kToilet);
  EXPECT_GT(n.stats.decisions, 0);
  EXPECT_EQ(n.stats.decisions_unlike_nearest, 0);
  int choices = 0;  // calls with two or more candidates
  auto last = MakeNavigationLoop(LoopConfig{}, std::make_unique<ScriptedSelector>([&](const GoalContext& c) {
    if (c.frontiers->size() >= 2) ++choices;
    return std::optional<size_t>(c.frontiers->size() - 1);
  }));
  const LoopRun l = Drive(scene, *last, {6.5, 2.0, 0.0}, api::ObjectCategory::kToilet);
  EXPECT_EQ(l.stats.decisions, choices);
  EXPECT_GT(l.stats.decisions_unlike_nearest, 0);
  EXPECT_LE(l.stats.decisions_unlike_nearest, l.stats.decisions);
}

// Each new exploration goal is recorded with its step and the chance its
// strategy gave it (for the harness's calibration); a search point is
// recorded without one (its chance is of the robot's own room), and so is
// every goal of a strategy that gives none.
TEST(NavigationLoop, RecordsEachNewGoalWithItsStrategysChance) {
  class Counting final : public GoalSelector {
   public:
    std::optional<Eigen::Vector2d> SearchPoint(const GoalContext&) override {
      if (point_given_) return std::nullopt;
      ++calls_;
      return Eigen::Vector2d(6.0, 1.5);  // in the living room, in reach: the first goal
    }
    void PointDone(const Eigen::Vector2d&, bool) override { point_given_ = true; }
    std::optional<size_t> Choose(const GoalContext& c) override {
      ++calls_;
      return c.frontiers->size() - 1;
    }
    double last_chance() const override { return 1.0 - 1.0 / (calls_ + 1.0); }  // rises with each call, below 1

   private:
    int calls_ = 0;
    bool point_given_ = false;
  };
  const auto scene = TwoRooms();
  auto loop = MakeNavigationLoop(LoopConfig{}, std::make_unique<Counting>());
  const LoopRun r = Drive(scene, *loop, {6.5, 2.0, 0.0}, api::ObjectCategory::kToilet);
  ASSERT_GT(r.stats.frontiers_chosen, 2);
  ASSERT_EQ(static_cast<int>(r.stats.goals.size()), r.stats.frontiers_chosen);
  EXPECT_LT(r.stats.goals.front().chance, 0.0) << "the search point, though the strategy's last_chance() is positive";
  double last = -1.0;  // the last chance recorded
  int with_chance = 0;
  for (size_t i = 0; i < r.stats.goals.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(r.stats.goals[i - 1].step, r.stats.goals[i].step);
    }
    if (r.stats.goals[i].chance < 0.0) continue;
    // A frontier taken from the strategy carries the chance of that call: later calls, larger chances.
    EXPECT_GT(r.stats.goals[i].chance, last);
    last = r.stats.goals[i].chance;
    ++with_chance;
  }
  EXPECT_GT(with_chance, 1);
  auto nearest = MakeNavigationLoop(LoopConfig{}, MakeNearestFrontierSelector());
  const LoopRun n = Drive(scene, *nearest, {6.5, 2.0, 0.0}, api::ObjectCategory::kToilet);
  ASSERT_FALSE(n.stats.goals.empty());
  for (const GoalChoice& g : n.stats.goals) EXPECT_LT(g.chance, 0.0);
}

// The sampling planner (OMPL's RRT-Connect on the agent's map) drives the
// loop from the living room through the door to the bed: every path it
// follows is one RRT-Connect found (none fell back to the grid field here),
// the trajectory is not the grid planner's, and a run repeats itself.
TEST(NavigationLoop, TheRrtConnectPlannerFindsTheBedThroughTheDoor) {
  const auto scene = TwoRooms();
  auto run = [&](const std::string& planner) {
    Params p;
    p["planner"] = planner;
    auto loop = MakeNavigationLoop(LoopConfigFrom(p), MakeNearestFrontierSelector());
    return Drive(scene, *loop, {6.5, 2.0, M_PI}, api::ObjectCategory::kBed);
  };
  const LoopRun rrt = run("rrt-connect"), again = run("rrt-connect"), grid = run("grid");
  EXPECT_EQ(rrt.reason, "target reached");
  // Within the success distance (1 m) of the bed's box (2 x 1.6 m at (1.1, 1.5)).
  EXPECT_LT(std::hypot(std::max(0.0, std::abs(rrt.end.x - 1.1) - 1.0), std::max(0.0, std::abs(rrt.end.y - 1.5) - 0.8)), 1.0);
  EXPECT_GT(rrt.stats.sampled_paths, 0);
  EXPECT_EQ(rrt.stats.sampled_path_failures, 0);
  EXPECT_EQ(grid.stats.sampled_paths, 0);
  EXPECT_EQ(grid.reason, "target reached");
  EXPECT_FALSE(rrt.steps == grid.steps && rrt.end.x == grid.end.x && rrt.end.y == grid.end.y) << "the flag changed nothing";
  EXPECT_EQ(again.steps, rrt.steps);
  EXPECT_EQ(again.end.x, rrt.end.x);
  EXPECT_EQ(again.end.y, rrt.end.y);
  Params bad;
  bad["planner"] = "prm";
  EXPECT_THROW(LoopConfigFrom(bad), Error);
}

// A strategy that declines every frontier: the loop looks around look_again
// times, then stops with the reason.
TEST(NavigationLoop, StopsWhenTheStrategyChoosesNothing) {
  const auto scene = TwoRooms();
  LoopConfig c;
  c.look_again = 1;
  auto policy = MakeNavigationLoop(c, std::make_unique<ScriptedSelector>([](const GoalContext&) {
    return std::optional<size_t>();
  }));
  const LoopRun r = Drive(scene, *policy, {6.5, 2.0, 0.0}, api::ObjectCategory::kToilet);
  EXPECT_EQ(r.reason, "the strategy chose no frontier");
  EXPECT_EQ(r.steps, 12 + 11 + 1);  // the start's turn, one more look, the stop
}

// The declared flags (what `zsonbench policies` lists and a suite row is
// keyed by) give the defaults of LoopConfig, one by one.
TEST(NavigationLoop, TheDeclaredFlagsGiveTheConfigsDefaults) {
  const LoopConfig d, c = LoopConfigFrom(Params{});
  EXPECT_EQ(c.stop_distance, d.stop_distance);
  EXPECT_EQ(c.min_confidence, d.min_confidence);
  EXPECT_EQ(c.min_share, d.min_share);
  EXPECT_EQ(c.min_detections, d.min_detections);
  EXPECT_EQ(c.candidate_confidence, d.candidate_confidence);
  EXPECT_EQ(c.replan_every, d.replan_every);
  EXPECT_EQ(c.initial_spin, d.initial_spin);
  EXPECT_EQ(c.look_again, d.look_again);
  EXPECT_EQ(c.face_turns, d.face_turns);
  EXPECT_EQ(c.min_frontier_cells, d.min_frontier_cells);
  EXPECT_EQ(c.planner, d.planner);
  EXPECT_EQ(c.clearance_cost, d.clearance_cost);
  EXPECT_EQ(c.turn_penalty, d.turn_penalty);
  EXPECT_EQ(c.lookahead, d.lookahead);
  EXPECT_EQ(c.min_unexplored_area, d.min_unexplored_area);
  EXPECT_EQ(c.explore_only, d.explore_only);
}

}  // namespace
}  // namespace zsn::agent
