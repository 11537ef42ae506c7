#include "agent/perception/detector.h"

#include <gtest/gtest.h>

namespace zsn::agent {
namespace {

TEST(Detector, ObservationDetectorPassesOnTheSensorsDetections) {
  api::Observation o;
  Detection toilet;
  toilet.category = api::ObjectCategory::kToilet;
  toilet.position = {1.0, 2.0, 0.4};
  o.detections = {toilet};
  ObservationDetector d;
  const auto out = d.Detect(o, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].category, api::ObjectCategory::kToilet);
  EXPECT_DOUBLE_EQ(out[0].position.y(), 2.0);
  o.detections.clear();
  EXPECT_TRUE(d.Detect(o, {}).empty());
}

TEST(Detector, ScriptedFake) {
  ScriptedDetector d([](int step) {
    std::vector<Detection> v;
    if (step == 3) v.push_back(Detection{});
    return v;
  });
  api::Observation o;
  o.step = 3;
  EXPECT_EQ(d.Detect(o, {}).size(), 1u);
  o.step = 4;
  EXPECT_TRUE(d.Detect(o, {}).empty());
}

}  // namespace
}  // namespace zsn::agent
