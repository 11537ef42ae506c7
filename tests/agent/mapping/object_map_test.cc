#include "agent/mapping/object_map.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(sofa->nearby, 9);  // 4 chair detections before it, itself, 4 after
  EXPECT_NEAR(sofa->share(), 1.0 / 9.0, 1e-12);
  EXPECT_EQ(m.Best(api::ObjectCategory::kSofa, 0.0, 0.5), nullptr);
  const ObjectHypothesis* chair = m.Best(api::ObjectCategory::kChair, 0.0, 0.5);
  ASSERT_NE(chair, nullptr);
  EXPECT_NEAR(chair->share(), 8.0 / 9.0, 1e-12);
}

}  // namespace
}  // namespace zsn::agent
