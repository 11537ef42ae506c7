#include "scenes/r2v/r2v_importer.h"

#include <gtest/gtest.h>

#include "scenes/grid/floor_grid.h"
#include "core/error.h"
#include "tests/scenes/data_dir.h"

namespace zsn::scenes {
namespace {

// A 400 x 300 px flat: bedroom (left) and kitchen (right) split by a wall at
// x = 200 with a 80 px door; an entrance door in the south wall. Doors are
// 80 px, so the scale is 0.8 m / 80 px = 0.01 m/px: the flat is 4 m x 3 m.
const char* kPlan = R"(0	0	400	0	wall	1	1
400	0	400	300	wall	1	1
400	300	0	300	wall	1	1
0	300	0	0	wall	1	1
200	0	200	300	wall	1	1
200	100	200	180	door	1	1
300	300	380	300	door	1	1
90	140	110	160	bedroom	1	1
290	140	310	160	kitchen	1	1
210	10	330	70	cooking_counter	1	1
)";

TEST(R2vImporter, ParsesAndRejectsMalformedLines) {
  EXPECT_EQ(ParseR2v(kPlan, "plan.txt").size(), 10u);
  try {
    ParseR2v("0 0 10 10 wall 1 1\n0 0 ten 10 wall 1 1\n", "bad.txt");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2:"), std::string::npos) << e.what();
  }
}

TEST(R2vImporter, RecoversRoomsDoorsAndScale) {
  const ImportOutcome out = ImportR2v(kPlan, "flat", "plan.txt");
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_NEAR(out.scale, 0.01, 1e-9);  // doors 0.8 m; the counter agrees within the median
  const Layout& l = out.layout;
  ASSERT_EQ(l.rooms.size(), 2u);
  EXPECT_EQ(l.rooms[0].type, api::RoomType::kBedroom);
  EXPECT_EQ(l.rooms[1].type, api::RoomType::kKitchen);
  // Each room is 2 m x 3 m between wall centre lines. The polygon runs through
  // the centres of the outermost floor cells of the 5 cm raster, beside walls
  // drawn 2 cells wide: 0.1 m comes off each side, so 1.8 m x 2.8 m.
  for (const Room& r : l.rooms) EXPECT_NEAR(Area(r.polygon), 1.8 * 2.8, 0.06);
  ASSERT_EQ(l.doors.size(), 2u);
  EXPECT_EQ(l.doors[0].rooms.size(), 2u);
  ASSERT_GE(l.exterior_door, 0);
  EXPECT_TRUE(l.doors[l.exterior_door].exterior);
  EXPECT_EQ(l.doors[l.exterior_door].rooms, std::vector<int>{1});
  ASSERT_EQ(l.objects.size(), 1u);
  EXPECT_EQ(l.objects[0].category, api::ObjectCategory::kCounter);
  EXPECT_EQ(l.objects[0].room, 1);
  EXPECT_NEAR(l.objects[0].size.x(), 1.2, 1e-9);
  // y is flipped: image row 300 (south wall) is y = 0.
  EXPECT_NEAR(l.doors[l.exterior_door].a.y(), 0.0, 1e-9);
  EXPECT_TRUE(CheckReachability(l, FloorGrid::Rasterize(l), 0.18).unreachable_rooms.empty());
}

TEST(R2vImporter, InfersAMissingDoor) {
  std::string plan = kPlan;
  plan.replace(plan.find("200\t100\t200\t180\tdoor"), std::string("200\t100\t200\t180\tdoor\t1\t1\n").size(), "");
  const ImportOutcome cut = ImportR2v(plan, "flat", "plan.txt");
  ASSERT_TRUE(cut.ok) << cut.reason;
  EXPECT_EQ(cut.added_doors, 1);  // the bedroom gets one through the shared wall
}

TEST(R2vImporter, OpenWallsAreRejected) {
  std::string plan = kPlan;
  plan.replace(plan.find("0\t300\t0\t0\twall"), std::string("0\t300\t0\t0\twall\t1\t1\n").size(), "");
  const ImportOutcome out = ImportR2v(plan, "flat", "plan.txt");
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.reason, "open walls around bedroom");
}

TEST(R2vImporter, SharedPlansMostlyImport) {
  ZSN_REQUIRE_SHARED_DATA("r2v-floorplans/plans/00");
  const std::string dir = testing::SharedDataDir() + "/r2v-floorplans/plans/00/19/d40dccd0897e4bb77ea3309a6b99/";
  const ImportOutcome out = ImportR2vFile(dir + "0002.txt", "r2v-sample");
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_GE(out.layout.rooms.size(), 10u);
  EXPECT_GT(FloorArea(out.layout), 40.0);
  EXPECT_LT(FloorArea(out.layout), 150.0);
}

// A far coordinate overflowed the grid's int size before the size guard.
TEST(R2vImporter, FarCoordinatesAreRejectedBeforeTheGridIsSized) {
  const std::string plan = std::string(kPlan) + "0\t0\t1e300\t0\twall\t1\t1\n";
  const ImportOutcome o = ImportR2v(plan, "far", "far.txt");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.reason.find("larger than 200 m"), std::string::npos) << o.reason;
}

}  // namespace
}  // namespace zsn::scenes
