#include "scenes/rplan/rplan_importer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "scenes/mesh/house_mesh.h"
#include "core/error.h"
#include "sim/nav/reachability.h"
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

// Living room (1) 60 x 50 px and, 4 px east of it, a bedroom (3) only 30 px
// tall: their facing edges differ in length, so the walls along them lie on one
// line but do not match end to end. An interior door (17) of 12 px between
// them, a front door (15) in the living room's south wall.
const char* kUneven = R"({"room_type": [1, 3, 17, 15],
 "boxes": [[10, 10, 70, 60], [74, 10, 124, 40], [70, 20, 74, 32], [30, 60, 42, 62]],
 "edges": [[10,10,70,10,1,0],[70,10,70,60,1,0],[70,60,10,60,1,0],[10,60,10,10,1,0],
           [74,10,124,10,3,0],[124,10,124,40,3,0],[124,40,74,40,3,0],[74,40,74,10,3,0],
           [70,20,74,20,17,0],[74,20,74,32,17,0],[74,32,70,32,17,0],[70,32,70,20,17,0],
           [30,60,42,60,15,0],[42,60,42,62,15,0],[42,62,30,62,15,0],[30,62,30,60,15,0]],
 "ed_rm": []})";

// An L-shaped living room (1) with an inside corner at (40, 35), a bedroom (3)
// in the notch 4 px away, a door (17) between them, 2 px deep as RPLAN draws
// doors inside the wall's gap, and a front door (15) in the living room's
// south wall.
const char* kL = R"({"room_type": [1, 3, 17, 15],
 "boxes": [[10, 10, 70, 60], [44, 39, 70, 60], [50, 36, 62, 38], [20, 60, 32, 62]],
 "edges": [[10,10,70,10,1,0],[70,10,70,35,1,0],[70,35,40,35,1,0],[40,35,40,60,1,0],[40,60,10,60,1,0],[10,60,10,10,1,0],
           [44,39,70,39,3,0],[70,39,70,60,3,0],[70,60,44,60,3,0],[44,60,44,39,3,0],
           [50,36,62,36,17,0],[62,36,62,38,17,0],[62,38,50,38,17,0],[50,38,50,36,17,0],
           [20,60,32,60,15,0],[32,60,32,62,15,0],[32,62,20,62,15,0],[20,62,20,60,15,0]],
 "ed_rm": []})";

HouseMesh Bare(const Layout& l) {
  HouseMeshOptions options;
  options.ceilings = false;
  return BuildHouseMesh(l, options);
}

// Obstacle cells of the navigable grid along the middle half of a door's line:
// none when the doorway is open through every wall (a door drawn into a
// corner may end inside the perpendicular wall, so its ends are not looked at).
int BlockedAlongDoor(const sim::NavGrid& grid, const Opening& d) {
  const Vec2 dir = (d.b - d.a).normalized();
  int blocked = 0;
  for (double t = 0.25 * d.width(); t <= 0.75 * d.width(); t += 0.02) {
    const cv::Point c = grid.spec().ToCell(d.a + t * dir);
    blocked += grid.obstacle().at<uint8_t>(c) != 0;
  }
  return blocked;
}

// Obstacle cells two cells or more inside a room's polygon (an unfurnished
// house: walls reaching into rooms).
int WallCellsInsideRooms(const Layout& l, const sim::NavGrid& grid) {
  const GridSpec& g = grid.spec();
  int cells = 0;
  for (const Room& r : l.rooms) {
    cv::Mat inside = cv::Mat::zeros(g.rows, g.cols, CV_8U);
    std::vector<cv::Point> poly;
    for (const Vec2& p : r.polygon) poly.push_back(g.ToCell(p));
    cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
    cv::erode(inside, inside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    cells += cv::countNonZero(inside & grid.obstacle());
  }
  return cells;
}

TEST(RplanImporter, NeighboursWithEdgesOfDifferentLengthsKeepTheirDoorOpen) {
  const ImportOutcome out = ImportRplan(kUneven, "p", "uneven.json");
  ASSERT_TRUE(out.ok) << out.reason;
  const Layout& l = out.layout;
  // One wall per place: no two pieces on one line overlap.
  for (const Wall& a : l.walls) {
    for (const Wall& b : l.walls) {
      if (a.id >= b.id) continue;
      const Vec2 d = (a.b - a.a).normalized();
      if (std::abs(d.dot((b.b - b.a).normalized())) < 0.999) continue;
      if (std::abs((b.a - a.a).dot(Vec2(-d.y(), d.x()))) > 0.02) continue;
      double b0 = (b.a - a.a).dot(d), b1 = (b.b - a.a).dot(d);
      if (b0 > b1) std::swap(b0, b1);
      const double overlap = std::min((a.b - a.a).norm(), b1) - std::max(0.0, b0);
      EXPECT_LT(overlap, 0.02) << "walls " << a.id << " and " << b.id;
    }
  }
  const HouseMesh mesh = Bare(l);
  const sim::NavGrid grid = sim::NavGrid::Build(l, mesh);
  for (const Opening& d : l.doors) {
    if (!d.exterior) {
      EXPECT_EQ(BlockedAlongDoor(grid, d), 0) << "door " << d.id;
    }
  }
  const sim::HouseReach reach = sim::CheckReach(l, grid);
  EXPECT_TRUE(reach.ok()) << reach.Reason(l);
  EXPECT_GT(reach.rooms[1].reachable, 0);
}

TEST(RplanImporter, WallsStayOutOfRoomsAtInsideCorners) {
  const ImportOutcome out = ImportRplan(kL, "p", "l.json");
  ASSERT_TRUE(out.ok) << out.reason;
  const Layout& l = out.layout;
  const sim::NavGrid grid = sim::NavGrid::Build(l, Bare(l));
  EXPECT_EQ(WallCellsInsideRooms(l, grid), 0);
  EXPECT_TRUE(sim::CheckReach(l, grid).ok());
}

TEST(RplanImporter, NarrowDoorsAreWidenedWithinTheSharedEdge) {
  RplanOptions wide;
  wide.min_door_width = 1.2;
  const ImportOutcome out = ImportRplan(kPlan, "p", "plan.json", wide);
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_NEAR(out.layout.doors[0].width(), 1.2, 0.011);
  // About its middle (px 36 of the 30..42 door box).
  const Vec2 m = 0.5 * (out.layout.doors[0].a + out.layout.doors[0].b);
  EXPECT_NEAR(m.y(), (256.0 - 36.0) * out.scale, 0.011);
  // The uneven bedroom shares 30 px (2 m) of edge with the living room: a
  // door may grow to that stretch, no further.
  wide.min_door_width = 5.0;
  const ImportOutcome uneven = ImportRplan(kUneven, "p", "uneven.json", wide);
  ASSERT_TRUE(uneven.ok) << uneven.reason;
  EXPECT_NEAR(uneven.layout.doors[0].width(), 30 * uneven.scale, 0.03);
}

// Every shipped RPLAN sample the importer accepts: every room reachable but in
// the few plans whose rooms share less edge than the robot needs (listed in
// docs/datasets.md; `scenes import` rejects them), and in the others every
// interior door open in the built mesh.
TEST(RplanImporter, SharedSamplesAreOpenAndReachable) {
  ZSN_REQUIRE_SHARED_DATA("rplan-samples");
  int houses = 0, doors = 0, failing = 0;
  std::string failures;
  for (const char* folder : {"rplan-samples/house_diffusion_motoki/datasets/rplan", "rplan-samples/houseganpp/data/json"}) {
    const std::filesystem::path root = std::filesystem::path(testing::SharedDataDir()) / folder;
    for (const auto& e : std::filesystem::directory_iterator(root)) {
      if (e.path().extension() != ".json") continue;
      ImportOutcome out;
      try {
        out = ImportRplanFile(e.path().string(), e.path().stem().string());
      } catch (const FormatError&) {
        continue;  // the few unreadable samples are counted by scenes import
      }
      if (!out.ok) continue;
      ++houses;
      const sim::NavGrid grid = sim::NavGrid::Build(out.layout, Bare(out.layout));
      // Where a plan has a one-pixel jog between rooms closer than the wall is
      // thick (29.json), a wall end may still show in a cell or two.
      EXPECT_LE(WallCellsInsideRooms(out.layout, grid), 4) << e.path();
      const sim::HouseReach reach = sim::CheckReach(out.layout, grid);
      if (!reach.ok()) {
        ++failing;
        failures += e.path().filename().string() + ": " + reach.Reason(out.layout) + "\n";
        continue;  // its doors may be narrower than the edge its rooms share
      }
      for (const Opening& d : out.layout.doors) {
        if (d.exterior) continue;
        ++doors;
        EXPECT_EQ(BlockedAlongDoor(grid, d), 0) << e.path() << " door " << d.id;
      }
    }
  }
  EXPECT_EQ(houses, 41);
  EXPECT_GT(doors, 200);
  EXPECT_LE(failing, 3) << failures;
}

TEST(RplanImporter, SharedSample) {
  ZSN_REQUIRE_SHARED_DATA("rplan-samples/house_diffusion_motoki/datasets/rplan/0.json");
  const ImportOutcome out = ImportRplanFile(testing::SharedDataDir() + "/rplan-samples/house_diffusion_motoki/datasets/rplan/0.json", "r");
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_GE(out.layout.rooms.size(), 4u);
}

// Fuzzing's find: only the first number of a box or an edge was checked, so
// an array in its place escaped as the JSON library's type_error.
TEST(RplanImporter, AnythingButNumbersInBoxesAndEdgesIsANamedError) {
  for (const char* plan : {R"({"room_type": [1], "boxes": [[0, [1], 2, 3]], "edges": []})",
                           R"({"room_type": [1], "boxes": [[0, 1, 2, 3]], "edges": [[0, 0, "x", 0]]})",
                           R"({"room_type": [99999999999], "boxes": [[0, 1, 2, 3]], "edges": []})"}) {
    EXPECT_THROW(ImportRplan(plan, "p", "x.json"), FormatError) << plan;
  }
}

}  // namespace
}  // namespace zsn::scenes
