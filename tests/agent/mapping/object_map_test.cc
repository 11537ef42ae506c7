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

}  // namespace
}  // namespace zsn::agent
