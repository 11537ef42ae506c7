#include "sim/nav/reachability.h"

#include <gtest/gtest.h>

#include "tests/scenes/fixtures.h"

namespace zsn::sim {
namespace {

scenes::HouseMesh Bare(const scenes::Layout& l) {
  scenes::HouseMeshOptions options;
  options.ceilings = false;
  return scenes::BuildHouseMesh(l, options);
}

TEST(Reachability, EveryRoomOfTheTwoRoomsIsReachable) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  const HouseReach r = CheckReach(l, Bare(l));
  EXPECT_TRUE(r.front_door);
  EXPECT_TRUE(r.seeded);
  ASSERT_EQ(r.rooms.size(), 2u);
  for (const RoomReach& room : r.rooms) {
    EXPECT_GT(room.navigable, 0);
    EXPECT_EQ(room.reachable, room.navigable) << "room " << room.room;
  }
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.Reason(l), "");
  EXPECT_EQ(ReachProblem(l, Bare(l)), "");
  // The start cell lies in the living room, just inside the front door (x 6..7, y 0).
  const scenes::Vec2 seed = NavGrid::Build(l, Bare(l)).spec().Center(r.seed.x, r.seed.y);
  EXPECT_GT(seed.x(), 5.9);
  EXPECT_LT(seed.x(), 7.1);
  EXPECT_GT(seed.y(), 0.0);
  EXPECT_LT(seed.y(), 0.6);
}

TEST(Reachability, AClosedDoorCutsTheBedroomOff) {
  scenes::Layout l = scenes::testing::TwoRooms();
  l.doors.erase(l.doors.begin());  // the bedroom's door
  l.exterior_door = 0;
  l.doors[0].id = 0;
  const HouseReach r = CheckReach(l, Bare(l));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.CutOff(), std::vector<int>{0});
  EXPECT_GT(r.rooms[0].navigable, 0);
  EXPECT_EQ(r.rooms[0].reachable, 0);
  EXPECT_EQ(r.Reason(l), "unreachable rooms (geometry): bedroom#0");
}

TEST(Reachability, FurnitureInTheDoorwayIsNamed) {
  scenes::Layout l = scenes::testing::TwoRooms();
  // A wardrobe across the bedroom side of the door (x = 4, y 1..2).
  scenes::ObjectInstance w = l.objects[0];
  w.id = 2;
  w.category = api::ObjectCategory::kFurniture;
  w.position = scenes::Vec3(3.7, 1.5, 0.0);
  w.size = scenes::Vec3(0.4, 1.6, 1.8);
  l.objects.push_back(w);
  const std::string why = ReachProblem(l, scenes::BuildHouseMesh(l));
  EXPECT_EQ(why, "furniture closes the way: unreachable rooms: bedroom#0");
}

// A 0.9 m x 0.9 m closet beyond the living room's east wall whose door a
// cabinet stands in front of: its floor is cut off, but it is under 1 m² of
// navigable floor (a pocket seen from outside), so the house passes; the
// bedroom behind a wardrobe does not (FurnitureInTheDoorwayIsNamed).
TEST(Reachability, APocketBehindFurnitureIsAllowed) {
  scenes::Layout l = scenes::testing::TwoRooms();
  scenes::Room closet;
  closet.id = 2;
  closet.type = api::RoomType::kCloset;
  closet.polygon = {{8.05, 1.0}, {8.95, 1.0}, {8.95, 1.9}, {8.05, 1.9}};
  l.rooms.push_back(closet);
  l.walls.push_back({5, {9.0, 0.95}, {9.0, 1.95}, 0.1, true});
  l.walls.push_back({6, {8.0, 0.95}, {9.0, 0.95}, 0.1, true});
  l.walls.push_back({7, {8.0, 1.95}, {9.0, 1.95}, 0.1, true});
  scenes::Opening d;
  d.id = 2;
  d.a = {8.0, 1.05};
  d.b = {8.0, 1.85};
  d.wall = 1;
  d.rooms = {1, 2};
  l.doors.push_back(d);
  EXPECT_EQ(ReachProblem(l, Bare(l)), "");  // open, and nothing in the way
  scenes::ObjectInstance cabinet = l.objects[0];
  cabinet.id = 3;
  cabinet.room = 1;
  cabinet.position = scenes::Vec3(7.7, 1.45, 0.0);
  cabinet.size = scenes::Vec3(0.4, 1.4, 1.0);
  l.objects.push_back(cabinet);
  const scenes::HouseMesh mesh = scenes::BuildHouseMesh(l);
  const HouseReach r = CheckReach(l, mesh);
  EXPECT_EQ(r.CutOff(), std::vector<int>{2});
  EXPECT_GT(r.rooms[2].navigable, 0);
  EXPECT_LT(r.rooms[2].navigable * 0.05 * 0.05, kMinCutOffFloor);
  EXPECT_EQ(ReachProblem(l, mesh), "");
}

TEST(Reachability, AHouseWithoutAFrontDoorIsSearchedFromItsLargestRoom) {
  scenes::Layout l = scenes::testing::TwoRooms();
  l.exterior_door = -1;
  const HouseReach r = CheckReach(l, Bare(l));
  EXPECT_FALSE(r.front_door);
  EXPECT_TRUE(r.seeded);
  EXPECT_TRUE(r.ok());
}

TEST(Reachability, ARoomNarrowerThanTheRobotHasNoNavigableFloor) {
  scenes::Layout l = scenes::testing::TwoRooms();
  // A 0.15 m niche beyond the living room's east wall, through a door.
  scenes::Room closet;
  closet.id = 2;
  closet.type = api::RoomType::kCloset;
  closet.polygon = {{8.05, 1.0}, {8.2, 1.0}, {8.2, 2.0}, {8.05, 2.0}};
  l.rooms.push_back(closet);
  l.walls.push_back({5, {8.25, 0.95}, {8.25, 2.05}, 0.1, true});
  l.walls.push_back({6, {8.0, 0.95}, {8.25, 0.95}, 0.1, true});
  l.walls.push_back({7, {8.0, 2.05}, {8.25, 2.05}, 0.1, true});
  scenes::Opening d;
  d.id = 2;
  d.a = {8.0, 1.1};
  d.b = {8.0, 1.9};
  d.wall = 1;
  d.rooms = {1, 2};
  l.doors.push_back(d);
  const HouseReach r = CheckReach(l, Bare(l));
  EXPECT_EQ(r.NoNavigableFloor(), std::vector<int>{2});
  EXPECT_TRUE(r.CutOff().empty());
  EXPECT_EQ(r.Reason(l), "rooms too narrow for the robot: closet#2");
}

}  // namespace
}  // namespace zsn::sim
