#include "agent/diffusion/plan_grid.h"

#include <gtest/gtest.h>

#include <queue>

#include "core/error.h"
#include "tests/agent/diffusion/test_plans.h"

namespace zsn::agent::diffusion {
namespace {

using testing::TwoRooms;

constexpr int kBed = static_cast<int>(api::RoomType::kBedroom);
constexpr int kKitchen = static_cast<int>(api::RoomType::kKitchen);

// The cell holding plan point (x, y) of a grid centred on (cx, cy).
std::pair<int, int> CellOf(const PlanGrid& g, double x, double y, double cx, double cy) {
  const double half = 0.5 * g.size * g.cell;
  return {static_cast<int>((cy + half - y) / g.cell), static_cast<int>((x - (cx - half)) / g.cell)};
}

TEST(Rasterize, RoomsWallsDoorsAndOutsideLandWhereThePlanPutsThem) {
  const PlanGrid g = Rasterize(TwoRooms());
  ASSERT_EQ(g.size, kGridSize);
  auto at = [&](double x, double y) {
    const auto [r, c] = CellOf(g, x, y, 4.0, 1.5);
    return static_cast<int>(g.at(r, c));
  };
  EXPECT_EQ(at(2.0, 1.5), kBed);
  EXPECT_EQ(at(6.0, 1.5), kKitchen);
  EXPECT_EQ(at(4.0, 1.45), kDoor);
  EXPECT_EQ(at(4.0, 0.5), kWall);
  EXPECT_EQ(at(4.0, 2.5), kWall);
  EXPECT_EQ(at(0.0, 1.5), kWall);
  EXPECT_EQ(at(-2.0, 1.5), kOutside);
  EXPECT_EQ(at(6.0, 5.0), kOutside);
  // About 4 m x 3 m of each room, less the wall cells.
  EXPECT_GT(g.Count(kBed), 0.6 * 12 / (kCellSize * kCellSize));
  EXPECT_LT(g.Count(kBed), 1.05 * 12 / (kCellSize * kCellSize));
  EXPECT_NEAR(g.Count(kBed), g.Count(kKitchen), 0.1 * g.Count(kBed));
}

// 4-connected flood over cells of the given classes from the first bedroom cell.
std::vector<bool> Flood(const PlanGrid& g, const std::vector<int>& passable) {
  std::vector<bool> seen(g.cells.size(), false);
  std::queue<int> q;
  for (size_t i = 0; i < g.cells.size(); ++i) {
    if (g.cells[i] == kBed) {
      q.push(static_cast<int>(i));
      seen[i] = true;
      break;
    }
  }
  while (!q.empty()) {
    const int i = q.front();
    q.pop();
    const int r = i / g.size, c = i % g.size;
    const int nb[4][2] = {{r + 1, c}, {r - 1, c}, {r, c + 1}, {r, c - 1}};
    for (const auto& n : nb) {
      if (!g.InBounds(n[0], n[1])) continue;
      const int j = n[0] * g.size + n[1];
      if (seen[j] || std::find(passable.begin(), passable.end(), g.cells[j]) == passable.end()) continue;
      seen[j] = true;
      q.push(j);
    }
  }
  return seen;
}

TEST(Rasterize, WallsCloseTheRoomsAndOnlyTheDoorJoinsThem) {
  for (const bool door : {true, false}) {
    const PlanGrid g = Rasterize(TwoRooms(door));
    const std::vector<bool> seen = Flood(g, {kBed, kKitchen, kDoor, kOutside});
    int kitchen = 0, outside = 0;
    for (size_t i = 0; i < g.cells.size(); ++i) {
      kitchen += seen[i] && g.cells[i] == kKitchen;
      outside += seen[i] && g.cells[i] == kOutside;
    }
    EXPECT_EQ(outside, 0) << "the exterior walls leak";
    if (door) {
      EXPECT_EQ(kitchen, g.Count(kKitchen));
    } else {
      EXPECT_EQ(kitchen, 0);
      EXPECT_EQ(g.Count(kDoor), 0);
    }
  }
}

TEST(Rasterize, CentreMovesTheWindowAndBigHousesAreCut) {
  RasterizeOptions o;
  o.size = 16;  // 4 m: smaller than the 8 m house
  o.center = scenes::Vec2(2.0, 1.5);
  const PlanGrid g = Rasterize(TwoRooms(), o);
  EXPECT_EQ(g.size, 16);
  EXPECT_GT(g.Count(kBed), 0);
  EXPECT_EQ(g.Count(kKitchen), 0);
  EXPECT_THROW(Rasterize(TwoRooms(), RasterizeOptions{0, 0.25}), Error);
}

TEST(Dihedral, EightDistinctTransformsThatKeepTheCountsAndCompose) {
  PlanGrid g(8, kOutside);
  g.at(0, 0) = kBed;
  g.at(0, 1) = kKitchen;
  g.at(2, 5) = kWall;
  std::vector<std::vector<uint8_t>> seen;
  for (int k = 0; k < 8; ++k) {
    const PlanGrid t = Dihedral(g, k);
    EXPECT_EQ(t.Count(kBed), 1);
    EXPECT_EQ(t.Count(kWall), 1);
    EXPECT_EQ(std::find(seen.begin(), seen.end(), t.cells), seen.end()) << "k = " << k << " repeats a transform";
    seen.push_back(t.cells);
  }
  EXPECT_EQ(Dihedral(g, 0).cells, g.cells);
  EXPECT_EQ(Dihedral(Dihedral(g, 4), 4).cells, g.cells);  // a flip twice
  EXPECT_EQ(Dihedral(Dihedral(Dihedral(Dihedral(g, 1), 1), 1), 1).cells, g.cells);  // four quarter turns
  EXPECT_EQ(Dihedral(Dihedral(g, 1), 1).cells, Dihedral(g, 2).cells);
  EXPECT_THROW(Dihedral(g, 8), Error);
}

TEST(CheckGrid, NamesWrongSizesAndClasses) {
  PlanGrid g(8, kOutside);
  EXPECT_NO_THROW(CheckGrid(g, 8, false, "g"));
  EXPECT_THROW(CheckGrid(g, 16, false, "g"), FormatError);
  g.at(1, 1) = kUnknown;
  EXPECT_THROW(CheckGrid(g, 8, false, "g"), FormatError);
  EXPECT_NO_THROW(CheckGrid(g, 8, true, "g"));
  g.at(1, 1) = 77;
  try {
    CheckGrid(g, 8, true, "the plan");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("the plan"), std::string::npos);
  }
}

}  // namespace
}  // namespace zsn::agent::diffusion
