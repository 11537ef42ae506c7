#include "benchmark/harness/target_sightings.h"

#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "scenes/layout/layout_json.h"
#include "scenes/mesh/house_mesh.h"

namespace zsn::bench {
namespace {

// One 4 x 4 m room; a toilet (id 1, 0.4 x 0.6 m) at (3.5, 2.0) against the
// east wall, a sink (id 2, 0.5 x 0.4 m) at (1.0, 3.7) on the north wall, and
// a second toilet (id 3) at (10, 10), outside the house: no cell sees it.
const char* kRoom = R"({
 "format": "zsonbench-layout", "version": 1,
 "name": "bath", "source": "test", "source_id": "inline", "wall_height": 2.5,
 "rooms": [{"id": 0, "type": "bathroom", "source_label": "bath",
   "polygon": [[0.05, 0.05], [3.95, 0.05], [3.95, 3.95], [0.05, 3.95]]}],
 "walls": [
  {"id": 0, "a": [0, 0], "b": [4, 0], "thickness": 0.1, "exterior": true},
  {"id": 1, "a": [4, 0], "b": [4, 4], "thickness": 0.1, "exterior": true},
  {"id": 2, "a": [4, 4], "b": [0, 4], "thickness": 0.1, "exterior": true},
  {"id": 3, "a": [0, 4], "b": [0, 0], "thickness": 0.1, "exterior": true}],
 "doors": [], "windows": [], "exterior_door": -1,
 "objects": [
  {"id": 1, "category": "toilet", "asset": "toilet", "room": 0, "position": [3.5, 2.0, 0.0], "yaw": 1.5707963,
   "size": [0.4, 0.6, 0.8], "placement": "wall", "mesh": "box"},
  {"id": 2, "category": "sink", "asset": "sink", "room": 0, "position": [1.0, 3.7, 0.0], "yaw": 3.1415926,
   "size": [0.5, 0.4, 0.9], "placement": "wall", "mesh": "box"},
  {"id": 3, "category": "toilet", "asset": "toilet", "room": -1, "position": [10.0, 10.0, 0.0], "yaw": 0.0,
   "size": [0.4, 0.6, 0.8], "placement": "middle", "mesh": "box"}]
})";

std::shared_ptr<const sim::SceneModel> Scene() {
  const scenes::Layout l = scenes::LayoutFromJson(nlohmann::json::parse(kRoom), "bath");
  return sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
}

constexpr api::ObjectCategory kToilet = api::ObjectCategory::kToilet;

TEST(JudgePoint, WhatLiesAtAPoint) {
  const auto scene = Scene();
  // The toilet's footprint spans x 3.2..3.8 (its depth 0.6 m along x, turned), y 1.8..2.2.
  EXPECT_EQ(JudgePoint({3.0, 2.0}, *scene, kToilet), TargetTruth::kTarget);  // 0.2 m from its face
  EXPECT_EQ(JudgePoint({2.5, 2.0}, *scene, kToilet), TargetTruth::kTarget);  // 0.7 m: within 0.75
  EXPECT_EQ(JudgePoint({2.4, 2.0}, *scene, kToilet), TargetTruth::kNothing);  // 0.8 m
  EXPECT_EQ(JudgePoint({1.0, 3.3}, *scene, kToilet), TargetTruth::kOtherObject);  // at the sink
  EXPECT_EQ(JudgePoint({10.0, 10.5}, *scene, kToilet), TargetTruth::kTargetNoView);
  EXPECT_EQ(JudgePoint({1.0, 3.3}, *scene, api::ObjectCategory::kSink), TargetTruth::kTarget);
  EXPECT_EQ(JudgePoint({2.5, 2.0}, *scene, kToilet, 0.5), TargetTruth::kNothing);
}

TEST(JudgeDetection, TheInstanceUnderMostOfTheMask) {
  const auto scene = Scene();
  api::Image<uint32_t> ids;
  ids.width = 4;
  ids.height = 2;
  ids.data = {1, 1, 1, 2,   // row 0: toilet, toilet, toilet, sink
              0, 0, 2, 2};  // row 1: structure, structure, sink, sink
  api::Detection d;
  d.category = kToilet;
  d.pixels = {0, 1, 2, 3};  // three of four on the toilet
  EXPECT_EQ(JudgeDetection(d, ids, *scene, kToilet), TargetTruth::kTarget);
  d.pixels = {3, 6, 7, 2};  // three on the sink
  EXPECT_EQ(JudgeDetection(d, ids, *scene, kToilet), TargetTruth::kOtherObject);
  d.pixels = {4, 5, 0};  // two on nothing
  EXPECT_EQ(JudgeDetection(d, ids, *scene, kToilet), TargetTruth::kNothing);
  d.pixels = {};
  EXPECT_EQ(JudgeDetection(d, ids, *scene, kToilet), TargetTruth::kNothing);
}

TEST(TargetSightings, FirstAndFirstTrueWithTheirDistances) {
  const auto scene = Scene();
  TargetSightings s(*scene, kToilet);
  api::Observation o;
  api::Image<uint32_t> instance;
  instance.width = 2;
  instance.height = 1;
  instance.data = {2, 1};  // the sink, the toilet
  o.pose = {1.0, 2.0, 0.0};
  o.step = 0;
  s.Observe(o, instance);  // no detections
  EXPECT_EQ(s.first().step, -1);
  api::Detection confused;
  confused.category = kToilet;
  confused.pixels = {0};  // the sink, called a toilet
  api::Detection sink;
  sink.category = api::ObjectCategory::kSink;
  sink.pixels = {0};  // not the target's category: not counted
  o.step = 4;
  o.detections = {confused, sink};
  s.Observe(o, instance);
  EXPECT_EQ(s.first().step, 4);
  EXPECT_EQ(s.first_true().step, -1);
  EXPECT_EQ(s.confused_detections(), 1);
  api::Detection real;
  real.category = kToilet;
  real.pixels = {1};
  o.step = 9;
  o.pose = {2.0, 2.0, 0.0};
  o.detections = {real};
  s.Observe(o, instance);
  o.step = 10;
  s.Observe(o, instance);
  EXPECT_EQ(s.first().step, 4);
  EXPECT_EQ(s.first_true().step, 9);
  EXPECT_EQ(s.true_detections(), 2);
  EXPECT_EQ(s.false_detections(), 0);
  // The distances are the geodesic to the toilet's view points from the poses then: from (1, 2) a metre more than
  // from (2, 2) (a straight way east along y = 2, the view points within a metre of the toilet's face at x 3.2).
  EXPECT_NEAR(s.first().distance - s.first_true().distance, 1.0, 0.06);
  EXPECT_LT(s.first_true().distance, 0.3);  // (2, 2) is 1.2 m from the face: within 0.2 m of a view point
}

TEST(Stuck, ACircleOverTheLastPoses) {
  std::vector<api::Pose> t;
  for (int i = 0; i < 50; ++i) t.push_back({0.1 * i, 0.0, 0.0});  // 4.9 m walked
  EXPECT_FALSE(Stuck(t, 100, 1.0));  // shorter than the window
  for (int i = 0; i < 100; ++i) t.push_back({5.0 + 0.3 * std::cos(i), 0.3 * std::sin(i), 0.0});
  EXPECT_TRUE(Stuck(t, 100, 1.0));
  EXPECT_FALSE(Stuck(t, 120, 1.0));  // the window reaches back into the walk
  t.push_back({7.0, 0.0, 0.0});
  EXPECT_FALSE(Stuck(t, 100, 1.0));  // the box from 4.7 to 7.0: half its diagonal over 1 m
}

TEST(PathAfter, MetresAfterAStep) {
  const std::vector<api::Pose> t = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {4, 6, 0}};
  EXPECT_DOUBLE_EQ(PathAfter(t, 0), 8.0);
  EXPECT_DOUBLE_EQ(PathAfter(t, 1), 7.0);
  EXPECT_DOUBLE_EQ(PathAfter(t, 3), 0.0);
  EXPECT_DOUBLE_EQ(PathAfter(t, 9), 0.0);
  EXPECT_DOUBLE_EQ(PathAfter(t, -1), -1.0);
}

}  // namespace
}  // namespace zsn::bench
