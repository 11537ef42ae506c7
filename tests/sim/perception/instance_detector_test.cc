#include "sim/perception/instance_detector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace zsn::sim {
namespace {

// A 160x120 frame: a 20x20-pixel object (instance 7) at the centre, 2 m away,
// everything else structure at 3 m.
// What the detector reads of a rendered frame.
struct Shot {
  api::Image<uint32_t> instance;
  api::Image<float> depth;
  api::Pose pose;
  int step = 0;
};

Shot Frame(double depth_of_object = 2.0, int size = 20) {
  Shot o;
  const int w = 160, h = 120;
  o.instance = {w, h, 1, std::vector<uint32_t>(w * h, 0)};
  o.depth = {w, h, 1, std::vector<float>(w * h, 3.0f)};
  for (int r = 60 - size / 2; r < 60 + size / 2; ++r) {
    for (int c = 80 - size / 2; c < 80 + size / 2; ++c) {
      o.instance.at(r, c) = 7;
      o.depth.at(r, c) = static_cast<float>(depth_of_object);
    }
  }
  o.pose = {1.0, 2.0, M_PI / 2};  // facing +y
  return o;
}

std::vector<api::Detection> Detect(const InstanceDetector& d, const Shot& f) {
  return d.Detect(f.instance, f.depth, f.pose, f.step, {});
}

const std::map<int, api::ObjectCategory> kSemantics = {{7, api::ObjectCategory::kToilet}};

InstanceDetectorConfig Perfect() {
  InstanceDetectorConfig c;
  c.recall = 1.0;
  c.far_recall = 1.0;
  c.false_positive_rate = 0.0;
  c.confusion = 0.0;
  return c;
}

TEST(InstanceDetector, BackProjectsTheCentre) {
  api::SensorSpec s;
  // The centre pixel pair straddles the axis: (59.5, 79.5) -> half a pixel off.
  const Eigen::Vector3d p = api::BackProject({1.0, 2.0, M_PI / 2}, s, 60, 80, 2.0);
  EXPECT_NEAR(p.y(), 4.0, 1e-9);   // 2 m ahead along +y
  EXPECT_NEAR(p.x(), 1.0, 0.02);   // half a pixel right of the axis
  EXPECT_NEAR(p.z(), 0.88, 0.02);
}

TEST(InstanceDetector, PerfectDetectorFindsTheObject) {
  auto d = InstanceDetector::Make(Perfect());
  d->Reset(kSemantics, 1);
  const auto out = Detect(*d, Frame());
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].category, api::ObjectCategory::kToilet);
  EXPECT_EQ(out[0].pixels.size(), 400u);
  EXPECT_EQ(out[0].min_row, 50);
  EXPECT_EQ(out[0].max_col, 89);
  EXPECT_NEAR(out[0].distance, 2.0, 1e-6);
  EXPECT_NEAR(out[0].position.y(), 4.0, 1e-6);
  EXPECT_NEAR(out[0].position.x(), 1.0, 0.05);
}

TEST(InstanceDetector, UnknownInstancesAreNotDetected) {
  auto d = InstanceDetector::Make(Perfect());
  d->Reset({}, 1);
  EXPECT_TRUE(Detect(*d, Frame()).empty());
}

TEST(InstanceDetector, RecallFallsWithDistanceAndSize) {
  InstanceDetectorConfig c = Perfect();
  c.recall = 0.9;
  c.far_recall = 0.2;
  auto d = InstanceDetector::Make(c);
  auto rate = [&](double depth, int size) {
    int hits = 0;
    for (int ep = 0; ep < 400; ++ep) {
      d->Reset(kSemantics, static_cast<uint64_t>(ep));
      hits += !Detect(*d, Frame(depth, size)).empty();
    }
    return hits / 400.0;
  };
  EXPECT_NEAR(rate(2.0, 20), 0.9, 0.05);        // close and big: the full recall
  EXPECT_NEAR(rate(5.0, 20), 0.9 * 0.2, 0.05);  // at max range: far_recall of it
  EXPECT_NEAR(rate(2.0, 2), 0.9 * 4 / 20.0, 0.05);  // 4 pixels of the 20 wanted
}

TEST(InstanceDetector, ConfusionAndFalsePositivesHappenAtTheirRates) {
  InstanceDetectorConfig c = Perfect();
  c.confusion = 0.5;
  c.false_positive_rate = 0.3;
  auto d = InstanceDetector::Make(c);
  int confused = 0, extra = 0;
  for (int ep = 0; ep < 400; ++ep) {
    d->Reset(kSemantics, static_cast<uint64_t>(ep));
    const auto out = Detect(*d, Frame());
    ASSERT_GE(out.size(), 1u);
    confused += out[0].category == api::ObjectCategory::kSink;  // the toilet's only look-alike
    extra += out.size() > 1;
  }
  EXPECT_NEAR(confused / 400.0, 0.5, 0.07);
  EXPECT_NEAR(extra / 400.0, 0.3, 0.07);
}

TEST(InstanceDetector, SameSeedSameDetections) {
  auto a = InstanceDetector::Make(), b = InstanceDetector::Make();
  a->Reset(kSemantics, 42);
  b->Reset(kSemantics, 42);
  const Shot f = Frame(4.0);
  const auto x = Detect(*a, f), y = Detect(*b, f);
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i].category, y[i].category);
}


// The ideal preset (the privileged detector oracle): a 2-pixel object at the
// far end of the range, which the default finds rarely, is found in every
// frame with its true category, its whole mask and score 1; never a false
// positive or a confusion.
TEST(InstanceDetector, TheIdealPresetSeesEverythingAsItIs) {
  const std::optional<InstanceDetectorConfig> ideal = DetectorPreset("ideal");
  ASSERT_TRUE(ideal);
  EXPECT_TRUE(ideal->ideal);
  auto d = InstanceDetector::Make(*ideal);
  int found = 0, others = 0;
  for (int step = 0; step < 50; ++step) {
    d->Reset(kSemantics, 100 + step);
    Shot o = Frame(4.9, 2);
    o.step = step;
    for (const api::Detection& x : Detect(*d, o)) {
      if (x.category == api::ObjectCategory::kToilet && x.pixels.size() == 4u && x.score == 1.0f) {
        ++found;
      } else {
        ++others;
      }
    }
  }
  EXPECT_EQ(found, 50);
  EXPECT_EQ(others, 0);
  // The default preset is the config's defaults; the open-vocabulary one is noisier.
  EXPECT_TRUE(*DetectorPreset("default") == InstanceDetectorConfig{});
  const InstanceDetectorConfig ov = *DetectorPreset("open-vocabulary");
  EXPECT_LT(ov.recall, InstanceDetectorConfig{}.recall);
  EXPECT_GT(ov.false_positive_rate, InstanceDetectorConfig{}.false_positive_rate);
  EXPECT_GT(ov.confusion, InstanceDetectorConfig{}.confusion);
  EXPECT_FALSE(DetectorPreset("perfect"));
  EXPECT_EQ(DetectorPresetNames().size(), 3u);
}

}  // namespace
}  // namespace zsn::sim
