#include "scenes/procgen/house_generator.h"

#include <gtest/gtest.h>

#include "scenes/layout/layout_json.h"
#include "core/rng.h"

namespace zsn::scenes {
namespace {

TEST(Rng, StreamIsFixed) {
  // mt19937_64's 10000th output for the default seed is fixed by the standard.
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ULL);
  Rng a(5), b(5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Uniform(), b.Uniform());
  Rng c(1);
  for (int i = 0; i < 1000; ++i) {
    const int k = c.Int(2, 4);
    EXPECT_GE(k, 2);
    EXPECT_LE(k, 4);
  }
}

TEST(HouseGenerator, SameSeedSameHouse) {
  EXPECT_EQ(LayoutToString(GenerateHouse(42)), LayoutToString(GenerateHouse(42)));
  EXPECT_NE(LayoutToString(GenerateHouse(42)), LayoutToString(GenerateHouse(43)));
}

TEST(HouseGenerator, RulesHoldOverManyHouses) {
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const Layout l = GenerateHouse(seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GE(l.rooms.size(), 4u);
    EXPECT_LE(l.rooms.size(), 15u);
    EXPECT_GE(FloorArea(l), 60.0);
    EXPECT_LE(FloorArea(l), 300.0);
    const HouseRules r = CheckHouseRules(l);
    EXPECT_TRUE(r.kitchen_next_to_dining);
    EXPECT_TRUE(r.bathroom_from_each_bedroom);
    EXPECT_TRUE(r.hallways_join_zones);
    EXPECT_TRUE(r.one_exterior_door);
    for (const Room& room : l.rooms) EXPECT_GT(SignedArea(room.polygon), 0.0);
  }
}

TEST(HouseGenerator, RuleCheckCatchesBrokenHouses) {
  Layout l = GenerateHouse(3);
  ASSERT_TRUE(CheckHouseRules(l).one_exterior_door);
  for (Opening& d : l.doors) d.exterior = true;  // many front doors
  EXPECT_FALSE(CheckHouseRules(l).one_exterior_door);
  Layout k = GenerateHouse(3);
  // Remove the kitchen-dining door.
  std::vector<Opening> kept;
  for (const Opening& d : k.doors) {
    bool kd = d.rooms.size() == 2 &&
              ((k.rooms[d.rooms[0]].type == api::RoomType::kKitchen && k.rooms[d.rooms[1]].type == api::RoomType::kDiningRoom) ||
               (k.rooms[d.rooms[1]].type == api::RoomType::kKitchen && k.rooms[d.rooms[0]].type == api::RoomType::kDiningRoom));
    if (!kd) kept.push_back(d);
  }
  if (kept.size() < k.doors.size()) {
    k.doors = kept;
    k.exterior_door = -1;
    for (size_t i = 0; i < k.doors.size(); ++i) {
      if (k.doors[i].exterior) k.exterior_door = static_cast<int>(i);
    }
    const HouseRules r = CheckHouseRules(k);
    EXPECT_FALSE(r.kitchen_next_to_dining);
    EXPECT_FALSE(r.every_room_reachable);
  }
}

TEST(HouseGenerator, BadConfigIsAnError) {
  HouseGeneratorConfig c;
  c.min_rooms = 9;
  c.max_rooms = 5;
  EXPECT_ANY_THROW(GenerateHouse(1, c));
}

}  // namespace
}  // namespace zsn::scenes
