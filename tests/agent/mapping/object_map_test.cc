#include "agent/mapping/object_map.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace zsn::agent {
namespace {

Detection At(api::ObjectCategory c, double x, double y, float score = 0.9f) {
  Detection d;
  d.category = c;
  d.position = {x, y, 0.5};
  d.score = score;
  return d;
}

TEST(ObjectMap, FusesNearbyDetectionsOfACategory) {
  ObjectMap m;
  m.Add({At(api::ObjectCategory::kBed, 1.0, 1.0)}, 0);
  m.Add({At(api::ObjectCategory::kBed, 1.4, 1.0)}, 1);           // 0.4 m away: the same bed
  m.Add({At(api::ObjectCategory::kBed, 4.0, 1.0)}, 2);           // another bed
  m.Add({At(api::ObjectCategory::kSofa, 1.2, 1.0, 0.5f)}, 3);    // another category
  ASSERT_EQ(m.objects().size(), 3u);
  EXPECT_NEAR(m.objects()[0].position.x(), 1.2, 1e-12);
  EXPECT_EQ(m.objects()[0].observations, 2);
  EXPECT_NEAR(m.objects()[0].confidence, 1.8, 1e-6);
  EXPECT_EQ(m.objects()[0].last_step, 1);
  EXPECT_EQ(m.Best(api::ObjectCategory::kBed), &m.objects()[0]);
  EXPECT_EQ(m.Best(api::ObjectCategory::kSofa, 1.0), nullptr);
  EXPECT_EQ(m.Best(api::ObjectCategory::kToilet), nullptr);
}

TEST(ObjectMap, AConfusedLabelStaysASmallShare) {
  ObjectMap m;
  // A chair seen 9 times, once mislabelled as a sofa, at the same place.
  for (int i = 0; i < 9; ++i) {
    m.Add({At(i == 4 ? api::ObjectCategory::kSofa : api::ObjectCategory::kChair, 2.0, 2.0)}, i);
  }
  const ObjectHypothesis* sofa = m.Best(api::ObjectCategory::kSofa);
  ASSERT_NE(sofa, nullptr);
  EXPECT_EQ(sofa->observations, 1);
  // At its one detection's spot: 8 chair labels and its own.
  EXPECT_NEAR(m.Share(*sofa), 1.0 / 9.0, 1e-12);
  EXPECT_EQ(m.Best(api::ObjectCategory::kSofa, 0.0, 0.5), nullptr);
  const ObjectHypothesis* chair = m.Best(api::ObjectCategory::kChair, 0.0, 0.5);
  ASSERT_NE(chair, nullptr);
  EXPECT_NEAR(m.Share(*chair), 8.0 / 9.0, 1e-12);  // 8 spots of 8 chairs and a sofa each: 64 / 72
}

// Objects side by side or stacked are not confusions of each other: a
// toilet 0.6 m from its sink, a TV 0.5 m above its cabinet, each seen as
// often as the other, keep the whole share; a sink label at the toilet's spot
// (0.1 m off its median) competes.
TEST(ObjectMap, NeighboursAreNotConfusions) {
  using O = api::ObjectCategory;
  ObjectMap m;
  for (int i = 0; i < 6; ++i) {
    Detection tv = At(O::kTvMonitor, 3.0, 1.0), cabinet = At(O::kCabinet, 3.0, 1.0);
    tv.position.z() = 0.9;
    cabinet.position.z() = 0.4;
    m.Add({At(O::kToilet, 1.0, 1.0), At(O::kSink, 1.6, 1.0), tv, cabinet}, i);
  }
  for (O c : {O::kToilet, O::kSink, O::kTvMonitor, O::kCabinet}) {
    const ObjectHypothesis* h = m.Best(c, 0.0, 0.5);
    ASSERT_NE(h, nullptr) << api::ObjectCategoryName(c);
    EXPECT_EQ(h->observations, 6);
    EXPECT_DOUBLE_EQ(m.Share(*h), 1.0);
  }
  m.Add({At(O::kSink, 1.1, 1.0)}, 6);  // the toilet called a sink, once: merged into the sink (0.5 m), competes at 0.1 m
  const ObjectHypothesis* toilet = m.Best(O::kToilet);
  ASSERT_NE(toilet, nullptr);
  EXPECT_NEAR(m.Share(*toilet), 36.0 / 42.0, 1e-12);  // 6 spots of 6 toilets and the sink label each
}

// Labels spread over several objects do not add up to an object: four
// chairs round a table, 0.7 m apart, each called a chair 10 times and a sofa
// twice (the detector's confusion). The sofa labels merge (within 0.75 m)
// into a hypothesis between the chairs, confident enough to believe and with
// few chair labels within 0.35 m of its mean; but at every spot of its own
// detections 10 chair labels outnumber its 2.
TEST(ObjectMap, ConfusionsSpreadOverObjectsStayASmallShare) {
  using O = api::ObjectCategory;
  ObjectMap m;
  const double xs[] = {1.0, 1.7, 1.0, 1.7}, ys[] = {1.0, 1.0, 1.7, 1.7};
  for (int i = 0; i < 12; ++i) {
    std::vector<Detection> frame;
    for (int c = 0; c < 4; ++c) frame.push_back(At(i % 6 == c % 2 ? O::kSofa : O::kChair, xs[c], ys[c]));
    m.Add(frame, i);
  }
  double sofa_confidence = 0.0;
  for (const ObjectHypothesis& h : m.objects()) {
    if (h.category == O::kSofa) sofa_confidence = std::max(sofa_confidence, h.confidence);
  }
  EXPECT_GE(sofa_confidence, 1.5);  // believed by confidence alone
  EXPECT_EQ(m.Best(O::kSofa, 1.5, 0.5), nullptr);
  const ObjectHypothesis* chair = m.Best(O::kChair, 1.5, 0.5);
  ASSERT_NE(chair, nullptr);
  EXPECT_NEAR(m.Share(*chair), 10.0 / 12.0, 1e-12);
}

// A detection at the depth sensor's far clamp has a direction, not a range:
// a hypothesis of such detections only is a lead (in objects(), never Best);
// the first ranged detection places it, and later far ones do not move it.
TEST(ObjectMap, DetectionsAtTheFarClampAreLeadsNotPlaces) {
  using O = api::ObjectCategory;
  ObjectMapConfig c;
  c.far_range = 4.95;
  ObjectMap m(c);
  auto far = [](double x) {
    Detection d = At(O::kTvMonitor, x, 1.0);
    d.distance = 5.0;
    return d;
  };
  for (int i = 0; i < 3; ++i) m.Add({far(5.0)}, i);
  ASSERT_EQ(m.objects().size(), 1u);
  EXPECT_EQ(m.objects()[0].ranged, 0);
  EXPECT_NEAR(m.objects()[0].confidence, 2.7, 1e-6);
  EXPECT_EQ(m.Best(O::kTvMonitor), nullptr);
  EXPECT_EQ(m.Share(m.objects()[0]), 0.0);
  Detection near = At(O::kTvMonitor, 5.5, 1.0);
  near.distance = 2.0;
  m.Add({near}, 3);
  m.Add({far(5.0)}, 4);
  ASSERT_EQ(m.objects().size(), 1u);
  const ObjectHypothesis* tv = m.Best(O::kTvMonitor, 0.0, 0.5);
  ASSERT_NE(tv, nullptr);
  EXPECT_EQ(tv->ranged, 1);
  EXPECT_EQ(tv->observations, 5);
  EXPECT_NEAR(tv->position.x(), 5.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.Share(*tv), 1.0);
}

}  // namespace
}  // namespace zsn::agent
