#include "core/taxonomy.h"

#include <gtest/gtest.h>

#include <set>

namespace zsn::api {
namespace {

TEST(Taxonomy, RoomNamesRoundTrip) {
  EXPECT_EQ(AllRoomTypes().size(), 15u);
  for (RoomType t : AllRoomTypes()) {
    ASSERT_TRUE(RoomTypeFromName(RoomTypeName(t)));
    EXPECT_EQ(*RoomTypeFromName(RoomTypeName(t)), t);
    EXPECT_EQ(*RoomTypeFromName(RoomTypeText(t)), t);
  }
  EXPECT_EQ(*RoomTypeFromName("Living Room"), RoomType::kLivingRoom);
  EXPECT_FALSE(RoomTypeFromName("spaceship"));
}

TEST(Taxonomy, SourceRoomMaps) {
  EXPECT_EQ(*RoomTypeFromMp3dCode('a'), RoomType::kBathroom);
  EXPECT_EQ(*RoomTypeFromMp3dCode('t'), RoomType::kToilet);
  EXPECT_EQ(*RoomTypeFromMp3dCode('f'), RoomType::kLivingRoom);
  EXPECT_FALSE(RoomTypeFromMp3dCode('Z'));
  EXPECT_FALSE(RoomTypeFromMp3dCode('-'));
  EXPECT_EQ(*RoomTypeFromMp3dLabel("family room"), RoomType::kLivingRoom);
  EXPECT_EQ(*RoomTypeFromMp3dLabel("laundry room"), RoomType::kLaundry);
  EXPECT_EQ(*RoomTypeFromMp3dLabel("staircase"), RoomType::kStairs);
  EXPECT_EQ(*RoomTypeFromR2vLabel("restroom"), RoomType::kToilet);
  EXPECT_EQ(*RoomTypeFromR2vLabel("corridor"), RoomType::kHallway);
  EXPECT_EQ(*RoomTypeFromR2vLabel("entrance"), RoomType::kEntryway);
  EXPECT_FALSE(RoomTypeFromR2vLabel("PS"));
  EXPECT_EQ(*RoomTypeFromRplanCode(1), RoomType::kLivingRoom);
  EXPECT_EQ(*RoomTypeFromRplanCode(8), RoomType::kOffice);
  EXPECT_EQ(*RoomTypeFromRplanCode(10), RoomType::kCloset);
  EXPECT_FALSE(RoomTypeFromRplanCode(17));
  EXPECT_EQ(*RoomTypeFromProcthor("LivingRoom"), RoomType::kLivingRoom);
}

TEST(Taxonomy, TargetSets) {
  EXPECT_EQ(Hm3dTargets().size(), 6u);
  EXPECT_EQ(Mp3dTargets().size(), 21u);
  const std::set<ObjectCategory> mp3d(Mp3dTargets().begin(), Mp3dTargets().end());
  for (ObjectCategory c : Hm3dTargets()) EXPECT_TRUE(mp3d.count(c)) << ObjectCategoryName(c);
  EXPECT_EQ(TargetSet("hm3d-6")->size(), 6u);
  EXPECT_EQ(TargetSet("all")->size(), static_cast<size_t>(kNumObjectCategories));
  EXPECT_FALSE(TargetSet("coco"));
}

TEST(Taxonomy, ObjectMaps) {
  EXPECT_EQ(*ObjectFromMpcat40("tv_monitor"), ObjectCategory::kTvMonitor);
  EXPECT_EQ(*ObjectFromMpcat40("chest_of_drawers"), ObjectCategory::kChestOfDrawers);
  EXPECT_EQ(*ObjectFromProcthor("ArmChair"), ObjectCategory::kChair);
  EXPECT_EQ(*ObjectFromProcthor("HousePlant"), ObjectCategory::kPlant);
  EXPECT_EQ(*ObjectFromProcthor("Television"), ObjectCategory::kTvMonitor);
  EXPECT_FALSE(ObjectFromProcthor("Apple"));
  EXPECT_EQ(*ObjectFromR2vFixture("washing_basin"), ObjectCategory::kSink);
  EXPECT_EQ(*ObjectFromR2vFixture("cooking_counter"), ObjectCategory::kCounter);
  for (ObjectCategory c : AllObjectCategories()) {
    EXPECT_EQ(*ObjectCategoryFromName(ObjectCategoryName(c)), c);
  }
}

TEST(Taxonomy, NormalizeLabel) {
  EXPECT_EQ(NormalizeLabel("  Dining Room "), "dining_room");
  EXPECT_EQ(NormalizeLabel("laundryroom/mudroom"), "laundryroom_mudroom");
  EXPECT_EQ(NormalizeLabel("a--b"), "a_b");
}

}  // namespace
}  // namespace zsn::api
