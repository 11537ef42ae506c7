#include "agent/eam/inpainter_input.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <queue>

#include "core/error.h"
#include "core/taxonomy.h"

namespace zsn::agent::eam {
namespace {

namespace diffusion = agent::diffusion;
constexpr int kBedroom = static_cast<int>(api::RoomType::kBedroom);
constexpr int kOffice = static_cast<int>(api::RoomType::kOffice);

// A 12 m square map of 0.2 m cells (60 x 60, origin at 0): one closed room
// whose walls (one cell thick) run along rows and columns 10 and 50 (x, y
// from 2 to 10 m), every cell inside seen and typed bedroom.
RoomTypeMap Room() {
  RoomTypeMap m;
  m.rows = m.cols = 60;
  m.cell = 0.2;
  m.type.assign(m.size(), -1);
  m.observed.assign(m.size(), 0);
  m.predicted.assign(m.size(), 0);
  m.confidence.assign(m.size(), 0.0f);
  m.obstacle.assign(m.size(), 0);
  m.tall.assign(m.size(), 0);
  for (int r = 10; r <= 50; ++r) {
    for (int c = 10; c <= 50; ++c) {
      const size_t i = static_cast<size_t>(r) * m.cols + c;
      m.observed[i] = 1;
      if (r == 10 || r == 50 || c == 10 || c == 50) {
        m.obstacle[i] = 1;
      } else {
        m.type[i] = static_cast<int8_t>(kBedroom);
      }
    }
  }
  return m;
}

// Furniture: the rectangle [r0, r1] x [c0, c1] becomes obstacles, untyped.
void Furnish(RoomTypeMap& m, int r0, int r1, int c0, int c1) {
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const size_t i = static_cast<size_t>(r) * m.cols + c;
      m.obstacle[i] = 1;
      m.type[i] = -1;
    }
  }
}

bool Wall(const std::vector<uint8_t>& walls, const RoomTypeMap& m, int r, int c) {
  return walls[static_cast<size_t>(r) * m.cols + c] != 0;
}

// The wall rule before this one (eam.cc until 2026-12-20), for comparison.
bool WallBefore(const RoomTypeMap& m, int r, int c) {
  auto obstacle = [&](int rr, int cc) {
    return rr >= 0 && cc >= 0 && rr < m.rows && cc < m.cols && m.obstacle[static_cast<size_t>(rr) * m.cols + cc];
  };
  if (!obstacle(r, c)) return false;
  static const int dr[4] = {0, 1, 1, 1};
  static const int dc[4] = {1, 0, 1, -1};
  for (int d = 0; d < 4; ++d) {
    int run = 1;
    for (int s = 1; s <= 2 && obstacle(r + s * dr[d], c + s * dc[d]); ++s) ++run;
    for (int s = 1; s <= 2 && obstacle(r - s * dr[d], c - s * dc[d]); ++s) ++run;
    if (run <= 2) return true;
  }
  return false;
}

// The model cells that are not walls, 4-connected to `start`, counted.
int Component(const diffusion::PlanGrid& g, int r0, int c0, bool* reaches_border) {
  std::vector<uint8_t> seen(g.cells.size(), 0);
  std::queue<std::pair<int, int>> q;
  q.push({r0, c0});
  seen[static_cast<size_t>(r0) * g.size + c0] = 1;
  int n = 0;
  *reaches_border = false;
  while (!q.empty()) {
    const auto [r, c] = q.front();
    q.pop();
    ++n;
    if (r == 0 || c == 0 || r == g.size - 1 || c == g.size - 1) *reaches_border = true;
    const int dr[4] = {1, -1, 0, 0}, dc[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int rr = r + dr[k], cc = c + dc[k];
      if (!g.InBounds(rr, cc) || g.at(rr, cc) == diffusion::kWall) continue;
      const size_t j = static_cast<size_t>(rr) * g.size + cc;
      if (!seen[j]) seen[j] = 1, q.push({rr, cc});
    }
  }
  return n;
}

TEST(InpainterInput, AFurnishedRoomStaysOneRoom) {
  RoomTypeMap m = Room();
  Furnish(m, 25, 30, 25, 32);  // a table in the middle (1.2 x 1.6 m)
  Furnish(m, 11, 20, 30, 37);  // a bed against the north... the wall at row 10 (2 x 1.6 m)
  Furnish(m, 40, 40, 20, 23);  // a sofa seen from one side: a thin face 0.8 m long
  Furnish(m, 44, 46, 40, 49);  // a counter against the east wall, 3 cells deep
  // The walls behind the bed and the counter were seen at wall height from across the room.
  for (int c = 28; c <= 39; ++c) m.tall[static_cast<size_t>(10) * m.cols + c] = 1;
  for (int r = 42; r <= 48; ++r) m.tall[static_cast<size_t>(r) * m.cols + 50] = 1;

  const std::vector<uint8_t> walls = WallCells(m);
  // Every cell of the four walls is a wall, and no cell of the furniture is one.
  for (int k = 10; k <= 50; ++k) {
    EXPECT_TRUE(Wall(walls, m, 10, k)) << "north wall, column " << k;
    EXPECT_TRUE(Wall(walls, m, 50, k)) << "south wall, column " << k;
    EXPECT_TRUE(Wall(walls, m, k, 10)) << "west wall, row " << k;
    EXPECT_TRUE(Wall(walls, m, k, 50)) << "east wall, row " << k;
  }
  for (int r = 11; r <= 49; ++r) {
    for (int c = 11; c <= 49; ++c) EXPECT_FALSE(Wall(walls, m, r, c)) << "furniture at row " << r << ", column " << c;
  }

  // On the model's grid: the room's inside is one region, closed by the walls.
  const PlanWindow window = InpainterWindow(m, Eigen::Vector2d(6.0, 6.0), diffusion::kGridSize, diffusion::kCellSize);
  EXPECT_NEAR(window.center.x(), 6.1, 1e-9);  // the seen part's centre: cells 10..50 are 2.0..10.2 m
  EXPECT_NEAR(window.center.y(), 6.1, 1e-9);
  const diffusion::PlanGrid g = InpainterInput(m, window);
  const int inside = window.IndexOf(Eigen::Vector2d(4.0, 8.0));
  ASSERT_GE(inside, 0);
  bool border = true;
  const int region = Component(g, inside / g.size, inside % g.size, &border);
  EXPECT_FALSE(border) << "the walls leave the room open";
  // The inside of 7.8 m x 7.8 m is about 31 x 31 model cells; one region holds it all.
  EXPECT_GE(region, 29 * 29);
  EXPECT_LE(region, 32 * 32);
  int bedroom = 0;
  for (uint8_t v : g.cells) bedroom += v == kBedroom;
  EXPECT_GT(bedroom, 25 * 25);

  // The rule before (an obstacle at most 2 cells across any of four
  // directions) made the furniture's corners and its one-sided face walls.
  EXPECT_TRUE(WallBefore(m, 25, 25));  // the table's corner
  EXPECT_TRUE(WallBefore(m, 40, 21));  // the sofa's face
  EXPECT_FALSE(Wall(walls, m, 25, 25));
  EXPECT_FALSE(Wall(walls, m, 40, 21));
}

TEST(InpainterInput, AWallSeenFromOneSideIsThinAndLongAndTallObstaclesAreWalls) {
  RoomTypeMap m = Room();
  // A partition seen from one side: a thin run 2 m long; a 0.8 m one is furniture.
  Furnish(m, 30, 30, 11, 20);
  Furnish(m, 20, 20, 30, 33);
  // A thick block seen at wall height (a wall behind furniture, merged with it).
  Furnish(m, 35, 38, 35, 38);
  m.tall[static_cast<size_t>(36) * m.cols + 36] = 1;
  const std::vector<uint8_t> walls = WallCells(m);
  for (int c = 11; c <= 20; ++c) EXPECT_TRUE(Wall(walls, m, 30, c)) << c;
  for (int c = 30; c <= 33; ++c) EXPECT_FALSE(Wall(walls, m, 20, c)) << c;
  EXPECT_TRUE(Wall(walls, m, 36, 36));
  EXPECT_FALSE(Wall(walls, m, 35, 35));
  WallRule no_tall;
  no_tall.tall = false;
  EXPECT_FALSE(Wall(WallCells(m, no_tall), m, 36, 36));
}

TEST(InpainterInput, UntypedAndUnseenCellsAreUnknownAndAMapWithoutLayersIsAnError) {
  RoomTypeMap m = Room();
  Furnish(m, 25, 34, 25, 34);  // a 2 m block: unknown on the model's grid, not a wall
  const PlanWindow window = InpainterWindow(m, Eigen::Vector2d::Zero(), diffusion::kGridSize, diffusion::kCellSize);
  const diffusion::PlanGrid g = InpainterInput(m, window);
  EXPECT_EQ(g.at(window.IndexOf(Eigen::Vector2d(6.0, 6.0)) / g.size, window.IndexOf(Eigen::Vector2d(6.0, 6.0)) % g.size),
            diffusion::kUnknown);
  const int outside = window.IndexOf(Eigen::Vector2d(11.0, 11.0));
  EXPECT_EQ(g.cells[outside], diffusion::kUnknown);
  // Nothing seen: the window is the robot's.
  RoomTypeMap empty = Room();
  std::fill(empty.observed.begin(), empty.observed.end(), 0);
  EXPECT_NEAR(InpainterWindow(empty, Eigen::Vector2d(3.0, 4.0), 64, 0.25).center.y(), 4.0, 1e-12);
  RoomTypeMap broken = Room();
  broken.obstacle.clear();
  EXPECT_THROW(WallCells(broken), Error);
  RoomTypeMap short_layer = Room();
  short_layer.observed_type.assign(5, -1);
  EXPECT_THROW(InpainterInput(short_layer, window), Error);
}

// A map whose seen types hold the inpainter's own answer (eam_seen_prediction)
// shows the inpainter the observed types: its input is what it was trained on.
TEST(InpainterInput, ShowsTheObservedTypesNotTheModelsAnswerOnSeenCells) {
  RoomTypeMap m = Room();
  m.observed_type = m.type;                                    // bedroom, as observed
  std::replace(m.type.begin(), m.type.end(), static_cast<int8_t>(kBedroom), static_cast<int8_t>(kOffice));
  const PlanWindow window = InpainterWindow(m, Eigen::Vector2d::Zero(), diffusion::kGridSize, diffusion::kCellSize);
  const diffusion::PlanGrid g = InpainterInput(m, window);
  int bedrooms = 0, offices = 0;
  for (uint8_t v : g.cells) bedrooms += v == kBedroom, offices += v == kOffice;
  EXPECT_GT(bedrooms, 400);  // 7.8 m square seen: about 31 x 31 model cells
  EXPECT_EQ(offices, 0);
  m.observed_type.clear();  // without the layer: the types
  const diffusion::PlanGrid h = InpainterInput(m, window);
  EXPECT_EQ(std::count(h.cells.begin(), h.cells.end(), static_cast<uint8_t>(kOffice)), bedrooms);
}

}  // namespace
}  // namespace zsn::agent::eam
