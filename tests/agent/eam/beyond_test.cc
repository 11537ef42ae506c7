#include "agent/eam/beyond.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/agent/eam/strip_fixture.h"

namespace zsn::agent::eam {
namespace {

using api::RoomType;

// The seen hallway strip of strip_fixture.h, no inpainter; both ends 2 m away.
struct Strip {
  EnvironmentalAttributesMap eam{Eigen::Vector2d(-6.0, -6.0), 12.0, EamConfig{}, nullptr, nullptr};
  MapFrame frame = testing::StripFrame();
  std::vector<Frontier> frontiers;

  Strip() {
    testing::SeeStrip(eam, frame);
    frontiers = testing::StripEnds(frame, 2.0, 2.0);
  }
  void Oracle(std::function<int(const Eigen::Vector2d&)> room_at) { eam.SetRoomOracle(room_at, /*unseen_too=*/true); }
};

double Total(const Beyond& b) {
  double s = 0.0;
  for (float x : b.area) s += x;
  return s;
}

// With the true rooms behind the strip's ends (a bathroom left, a bedroom
// right, outside beyond |y| > 3), each end's region holds its own room, and
// the outside cells count as outside, not as room area.
TEST(RegionsBeyond, EachFrontierGetsTheRoomItOpensOnto) {
  Strip s;
  s.Oracle([](const Eigen::Vector2d& p) {
    if (std::abs(p.y()) > 3.0) return -1;
    if (p.x() < -2.0) return static_cast<int>(RoomType::kBathroom);
    if (p.x() > 2.0) return static_cast<int>(RoomType::kBedroom);
    return static_cast<int>(RoomType::kHallway);
  });
  const std::vector<Beyond> b = RegionsBeyond(s.eam, s.frontiers, s.frame, {6.0, 1.0});
  ASSERT_EQ(b.size(), 2u);
  const int bath = static_cast<int>(RoomType::kBathroom), bed = static_cast<int>(RoomType::kBedroom);
  // Left: the bathroom's cells within 6 m of the end (x from -6 to -2, |y| <= 3: up to 24 m^2).
  EXPECT_GT(b[0].area[bath], 15.0);
  EXPECT_LE(b[0].area[bath], 24.0 + 1e-3);
  EXPECT_EQ(b[0].area[bed], 0.0f);
  EXPECT_GT(b[1].area[bed], 15.0);
  EXPECT_EQ(b[1].area[bath], 0.0f);
  // Unknown hallway cells above and below the strip are shared out; outside cells are counted apart.
  EXPECT_GT(b[0].outside, 1.0);
  EXPECT_EQ(b[0].unknown, 0.0);  // the oracle believes something of every cell
  EXPECT_EQ(b[0].context, 0.0);
  // Every unknown cell within reach goes to one frontier: the two regions do
  // not overlap and together hold no more than the unknown cells of the map.
  const double unknown_cells = 144.0 - 4.0 * 2.0;
  EXPECT_LE(Total(b[0]) + Total(b[1]) + b[0].outside + b[1].outside, unknown_cells + 1e-3);
}

// Without any belief the region is unknown area, except its first metre,
// which continues the room seen at the frontier (the hallway).
TEST(RegionsBeyond, WithoutBeliefItIsUnknownAreaBeyondTheSeenRoomsContinuation) {
  Strip s;
  const std::vector<Beyond> b = RegionsBeyond(s.eam, s.frontiers, s.frame, {6.0, 1.0});
  const int hall = static_cast<int>(RoomType::kHallway);
  for (const Beyond& x : b) {
    EXPECT_GT(x.unknown, 10.0);
    EXPECT_NEAR(x.area[hall], x.context, 1e-3);
    EXPECT_GT(x.context, 1.0);   // about 2 m of frontier x 1 m, and around its ends
    EXPECT_LT(x.context, 8.0);
    EXPECT_EQ(x.outside, 0.0);
  }
  const std::vector<Beyond> none = RegionsBeyond(s.eam, s.frontiers, s.frame, {6.0, 0.0});
  EXPECT_EQ(none[0].context, 0.0);
  EXPECT_NEAR(none[0].unknown, b[0].unknown + b[0].context, 1e-3);
  // A shallower region is smaller.
  const std::vector<Beyond> near = RegionsBeyond(s.eam, s.frontiers, s.frame, {2.0, 1.0});
  EXPECT_LT(near[0].unknown + near[0].context, 0.5 * (b[0].unknown + b[0].context));
}

// A seen obstacle closes a frontier: the right end walled off just beyond it
// opens onto nothing, and its unknown goes to the left end instead.
TEST(RegionsBeyond, ASeenWallClosesTheRegion) {
  Strip s;
  const std::vector<Beyond> open = RegionsBeyond(s.eam, s.frontiers, s.frame, {6.0, 0.0});
  s.frame.grid(cv::Rect(80, 46, 4, 28)).setTo(static_cast<int>(Cell::kObstacle));
  s.frame.grid(cv::Rect(36, 46, 48, 4)).setTo(static_cast<int>(Cell::kObstacle));
  s.frame.grid(cv::Rect(36, 70, 48, 4)).setTo(static_cast<int>(Cell::kObstacle));
  s.eam.SetOccupancy(s.frame);
  const std::vector<Beyond> closed = RegionsBeyond(s.eam, s.frontiers, s.frame, {6.0, 0.0});
  EXPECT_EQ(closed[1].unknown, 0.0);
  EXPECT_GE(closed[0].unknown, open[0].unknown);
  EXPECT_THROW(RegionsBeyond(s.eam, s.frontiers, s.frame, {-1.0, 0.0}), Error);
}

// A wall whose two halves meet only at a corner still closes the region: no
// diagonal step between two obstacle cells. On the EAM's 0.2 m cells (two
// of the map's), the right end (EAM column 39) is walled by column 40 down
// to row 29 and column 41 from row 30 on, the strip's sides by rows 23-24
// and 35-36; the only way past is the diagonal from (40, 30) to (41, 29).
TEST(RegionsBeyond, NoRegionLeaksThroughTheCornerOfTwoWalls) {
  Strip s;
  s.frame.grid(cv::Rect(80, 46, 2, 14)).setTo(static_cast<int>(Cell::kObstacle));
  s.frame.grid(cv::Rect(82, 60, 2, 14)).setTo(static_cast<int>(Cell::kObstacle));
  s.frame.grid(cv::Rect(36, 46, 48, 4)).setTo(static_cast<int>(Cell::kObstacle));
  s.frame.grid(cv::Rect(36, 70, 48, 4)).setTo(static_cast<int>(Cell::kObstacle));
  s.eam.SetOccupancy(s.frame);
  const std::vector<Beyond> b = RegionsBeyond(s.eam, s.frontiers, s.frame, {6.0, 0.0});
  ASSERT_EQ(b.size(), 2u);
  // The pocket of column 40, rows 30-34: 5 cells of 0.04 m^2, and nothing past it.
  EXPECT_NEAR(b[1].unknown, 0.2, 1e-6);
}

// The regions are shared among all the frontiers given (MHR passes every
// frontier, shown or not): a third frontier in the unknown beyond the left
// end takes the cells nearer it, and the left end's region shrinks.
TEST(RegionsBeyond, AnotherFrontierNearerARegionTakesItsCells) {
  Strip s;
  const std::vector<Beyond> two = RegionsBeyond(s.eam, s.frontiers, s.frame, {6.0, 0.0});
  std::vector<Frontier> three = s.frontiers;
  Frontier f;
  for (int x = 25; x < 35; ++x) f.cells.push_back({x, 30});  // 2-3 m beyond the left end, unknown cells
  f.centroid = s.frame.Center({30, 30});
  three.push_back(f);
  const std::vector<Beyond> b = RegionsBeyond(s.eam, three, s.frame, {6.0, 0.0});
  ASSERT_EQ(b.size(), 3u);
  EXPECT_LT(b[0].unknown, two[0].unknown);
  EXPECT_GT(b[2].unknown, 0.0);
}

}  // namespace
}  // namespace zsn::agent::eam
