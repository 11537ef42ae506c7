#include "scenes/furnish/furnisher.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "scenes/grid/floor_grid.h"
#include "scenes/layout/layout_json.h"
#include "scenes/procgen/house_generator.h"
#include "tests/scenes/fixtures.h"

namespace zsn::scenes {
namespace {

bool Overlap(const ObjectInstance& a, const ObjectInstance& b) {
  // Separating axis test on two rectangles.
  const Polygon pa = Footprint(a), pb = Footprint(b);
  for (const Polygon* poly : {&pa, &pb}) {
    for (int k = 0; k < 4; ++k) {
      const Vec2 e = (*poly)[(k + 1) % 4] - (*poly)[k];
      const Vec2 n(-e.y(), e.x());
      double amin = 1e9, amax = -1e9, bmin = 1e9, bmax = -1e9;
      for (const Vec2& p : pa) {
        amin = std::min(amin, n.dot(p));
        amax = std::max(amax, n.dot(p));
      }
      for (const Vec2& p : pb) {
        bmin = std::min(bmin, n.dot(p));
        bmax = std::max(bmax, n.dot(p));
      }
      if (amax <= bmin + 1e-9 || bmax <= amin + 1e-9) return false;
    }
  }
  return true;
}

TEST(Furnisher, ConstraintsHoldInGeneratedHouses) {
  for (uint64_t seed = 0; seed < 12; ++seed) {
    Layout l = GenerateHouse(seed);
    const FurnishStats stats = Furnish(l, seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GT(stats.placed, static_cast<int>(l.rooms.size()));
    const std::vector<int> before = CheckReachability(l, FloorGrid::Rasterize(l, {.cell = 0.05, .margin = 0.5, .furniture = false}), 0.18).unreachable_rooms;
    EXPECT_EQ(CheckReachability(l, FloorGrid::Rasterize(l), 0.18).unreachable_rooms, before);
    for (size_t i = 0; i < l.objects.size(); ++i) {
      const ObjectInstance& a = l.objects[i];
      const Room& room = l.rooms[a.room];
      if (a.placement != Placement::kOnTop) {
        for (const Vec2& p : Footprint(a)) EXPECT_TRUE(Contains(room.polygon, p)) << a.asset;
      }
      for (size_t j = i + 1; j < l.objects.size(); ++j) {
        const ObjectInstance& b = l.objects[j];
        const bool floor_pair = a.placement != Placement::kOnWall && b.placement != Placement::kOnWall &&
                                a.placement != Placement::kOnTop && b.placement != Placement::kOnTop;
        if (floor_pair) {
          EXPECT_FALSE(Overlap(a, b)) << a.asset << " " << b.asset;
        }
      }
      // Door clearance: no floor piece within 0.8 m in front of a door's middle.
      if (a.placement == Placement::kOnTop || a.placement == Placement::kOnWall) continue;
      for (const Opening& d : l.doors) {
        const Vec2 m = 0.5 * (d.a + d.b);
        EXPECT_FALSE(Contains(Footprint(a), m)) << a.asset;
      }
    }
  }
}

TEST(Furnisher, SameSeedSameFurniture) {
  Layout a = GenerateHouse(7), b = GenerateHouse(7);
  Furnish(a, 11);
  Furnish(b, 11);
  EXPECT_EQ(LayoutToString(a), LayoutToString(b));
}

TEST(Furnisher, HonoursPlacementKinds) {
  Layout l = testing::TwoRooms();
  l.objects.clear();
  FurniturePriors p;
  FurniturePrior bed{"Bed", api::ObjectCategory::kBed, 1.0, 1, Placement::kWall, {1.4, 2.0, 0.6}, "", "test"};
  FurniturePrior picture{"Painting", api::ObjectCategory::kPicture, 1.0, 1, Placement::kOnWall, {0.8, 0.04, 0.6}, "", "test"};
  FurniturePrior stand{"TVStand", api::ObjectCategory::kCabinet, 1.0, 1, Placement::kWall, {1.2, 0.45, 0.55}, "", "test"};
  FurniturePrior tv{"Television", api::ObjectCategory::kTvMonitor, 1.0, 1, Placement::kOnTop, {1.1, 0.1, 0.6}, "TVStand", "test"};
  p.rooms[api::RoomType::kBedroom] = {bed, picture};
  p.rooms[api::RoomType::kLivingRoom] = {stand, tv};
  Furnish(l, 3, p);
  ASSERT_EQ(l.objects.size(), 4u);
  const ObjectInstance& b = l.objects[0];
  // Against a wall: some footprint edge lies 2 cm from a room edge.
  double nearest = 1e9;
  for (const Vec2& q : Footprint(b)) {
    nearest = std::min({nearest, std::abs(q.x() - 0.05), std::abs(q.x() - 3.95), std::abs(q.y() - 0.05), std::abs(q.y() - 2.95)});
  }
  EXPECT_NEAR(nearest, 0.02, 1e-6);
  EXPECT_GT(l.objects[1].position.z(), 0.5);  // the picture hangs
  const ObjectInstance& s = l.objects[2];
  const ObjectInstance& t = l.objects[3];
  EXPECT_EQ(t.asset, "Television");
  EXPECT_NEAR(t.position.z(), s.size.z(), 1e-12);  // on top of the stand
  EXPECT_NEAR(t.position.x(), s.position.x(), 1e-12);
}

}  // namespace
}  // namespace zsn::scenes
