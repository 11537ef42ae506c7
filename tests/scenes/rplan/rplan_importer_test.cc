#include "scenes/rplan/rplan_importer.h"

#include <gtest/gtest.h>

#include "sim/api/error.h"
#include "tests/scenes/data_dir.h"

namespace zsn::scenes {
namespace {

// Living room (1) and bedroom (3) 4 px apart, an interior door (17) of 12 px
// between them and a front door (15) in the living room's south wall.
const char* kPlan = R"({"room_type": [1, 3, 17, 15],
 "boxes": [[10, 10, 70, 60], [74, 10, 124, 60], [70, 30, 74, 42], [30, 60, 42, 62]],
 "edges": [[10,10,70,10,1,0],[70,10,70,60,1,0],[70,60,10,60,1,0],[10,60,10,10,1,0],
           [74,10,124,10,3,0],[124,10,124,60,3,0],[124,60,74,60,3,0],[74,60,74,10,3,0],
           [70,30,74,30,17,0],[74,30,74,42,17,0],[74,42,70,42,17,0],[70,42,70,30,17,0],
           [30,60,42,60,15,0],[42,60,42,62,15,0],[42,62,30,62,15,0],[30,62,30,60,15,0]],
 "ed_rm": []})";

TEST(RplanImporter, ReadsRoomsDoorsAndScale) {
  const ImportOutcome out = ImportRplan(kPlan, "p", "plan.json");
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_NEAR(out.scale, 0.8 / 12.0, 1e-12);
  const Layout& l = out.layout;
  ASSERT_EQ(l.rooms.size(), 2u);
  EXPECT_EQ(l.rooms[0].type, api::RoomType::kLivingRoom);
  EXPECT_EQ(l.rooms[1].type, api::RoomType::kBedroom);
  EXPECT_NEAR(Area(l.rooms[0].polygon), 60 * 50 * out.scale * out.scale, 1e-9);
  ASSERT_EQ(l.doors.size(), 2u);
  EXPECT_EQ(l.doors[0].rooms, (std::vector<int>{1, 0}));
  EXPECT_TRUE(l.doors[1].exterior);
  EXPECT_EQ(l.exterior_door, 1);
}

TEST(RplanImporter, BadFilesNameTheProblem) {
  EXPECT_THROW(ImportRplan("{", "p", "x.json"), FormatError);
  try {
    ImportRplan(R"({"room_type": [1], "boxes": [], "edges": []})", "p", "x.json");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("room_type has 1 entries but boxes 0"), std::string::npos);
  }
}

TEST(RplanImporter, SharedSample) {
  ZSN_REQUIRE_SHARED_DATA("rplan-samples/house_diffusion_motoki/datasets/rplan/0.json");
  const ImportOutcome out = ImportRplanFile(testing::SharedDataDir() + "/rplan-samples/house_diffusion_motoki/datasets/rplan/0.json", "r");
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_GE(out.layout.rooms.size(), 4u);
}

}  // namespace
}  // namespace zsn::scenes
