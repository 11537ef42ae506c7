#include "scenes/layout/layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/scenes/fixtures.h"

namespace zsn::scenes {
namespace {

TEST(Layout, PolygonArea) {
  const Polygon square = {{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  EXPECT_DOUBLE_EQ(SignedArea(square), 6.0);
  const Polygon cw(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(SignedArea(cw), -6.0);
  EXPECT_DOUBLE_EQ(Area(cw), 6.0);
  // An L: 2x2 minus the 1x1 top-right corner.
  const Polygon ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(Area(ell), 3.0);
  EXPECT_TRUE(Contains(ell, {0.5, 1.5}));
  EXPECT_FALSE(Contains(ell, {1.5, 1.5}));
  const Vec2 c = Centroid(square);
  EXPECT_DOUBLE_EQ(c.x(), 1.0);
  EXPECT_DOUBLE_EQ(c.y(), 1.5);
}

TEST(Layout, FootprintRotates) {
  ObjectInstance o;
  o.position = {1, 1, 0};
  o.size = {2, 1, 1};
  o.yaw = M_PI / 2;
  const Polygon f = Footprint(o);
  // Rotated 90 degrees: 1 m along x, 2 m along y.
  double minx = 1e9, maxx = -1e9, miny = 1e9, maxy = -1e9;
  for (const Vec2& p : f) {
    minx = std::min(minx, p.x());
    maxx = std::max(maxx, p.x());
    miny = std::min(miny, p.y());
    maxy = std::max(maxy, p.y());
  }
  EXPECT_NEAR(maxx - minx, 1.0, 1e-12);
  EXPECT_NEAR(maxy - miny, 2.0, 1e-12);
  EXPECT_NEAR(Area(f), 2.0, 1e-12);
}

TEST(Layout, BoundsAndArea) {
  const Layout l = testing::TwoRooms();
  auto [lo, hi] = Bounds(l);
  EXPECT_DOUBLE_EQ(lo.x(), 0.0);
  EXPECT_DOUBLE_EQ(hi.x(), 8.0);
  EXPECT_DOUBLE_EQ(hi.y(), 3.0);
  EXPECT_NEAR(FloorArea(l), 2 * 3.9 * 2.9, 1e-9);
  EXPECT_EQ(RoomIndex(l, 1), 1);
  EXPECT_EQ(RoomIndex(l, 7), -1);
}

// A 0.4 m door on the x axis from 0 to 0.4 whose line runs between its rooms
// for x in [-0.1, 2.0]: widened to 0.7 m about its middle (0.2) it would reach
// -0.15, so it is shifted to start at the stretch's end: [-0.1, 0.6].
TEST(Layout, FitDoorGrowsAndMovesWithinItsStretch) {
  Opening door;
  door.a = Vec2(0.0, 0.0);
  door.b = Vec2(0.4, 0.0);
  const auto fits = [](const Vec2& p) { return p.x() >= -0.1 && p.x() <= 2.0; };
  ASSERT_TRUE(FitDoor(door, 0.7, fits));
  EXPECT_NEAR(door.a.x(), -0.1, 0.002);
  EXPECT_NEAR(door.b.x(), 0.6, 0.002);
  EXPECT_NEAR(door.width(), 0.7, 0.011);
  EXPECT_DOUBLE_EQ(door.a.y(), 0.0);
  // Already as wide: unchanged.
  EXPECT_FALSE(FitDoor(door, 0.7, fits));
  // Reversed direction keeps its direction; a stretch shorter than the
  // minimum gives the whole stretch.
  Opening back;
  back.a = Vec2(0.4, 0.0);
  back.b = Vec2(0.0, 0.0);
  ASSERT_TRUE(FitDoor(back, 0.7, [](const Vec2& p) { return p.x() >= -0.05 && p.x() <= 0.5; }));
  EXPECT_GT(back.a.x(), back.b.x());
  EXPECT_NEAR(back.b.x(), -0.05, 0.011);
  EXPECT_NEAR(back.a.x(), 0.5, 0.011);
  // A stretch no longer than the door: left as it is, never narrowed.
  Opening tight;
  tight.a = Vec2(0.0, 0.0);
  tight.b = Vec2(0.4, 0.0);
  EXPECT_FALSE(FitDoor(tight, 0.7, [](const Vec2& p) { return p.x() >= 0.05 && p.x() <= 0.35; }));
  EXPECT_DOUBLE_EQ(tight.a.x(), 0.0);
  EXPECT_DOUBLE_EQ(tight.b.x(), 0.4);
  // A wide door reaching 0.2 m past its stretch's end moves in, keeping its width.
  Opening corner;
  corner.a = Vec2(-0.2, 0.0);
  corner.b = Vec2(0.8, 0.0);
  ASSERT_TRUE(FitDoor(corner, 0.7, fits));
  EXPECT_NEAR(corner.a.x(), -0.1, 0.011);
  EXPECT_NEAR(corner.b.x(), 0.9, 0.011);
  // Fits nowhere along it: unchanged.
  Opening shut;
  shut.a = Vec2(0.0, 0.0);
  shut.b = Vec2(0.4, 0.0);
  EXPECT_FALSE(FitDoor(shut, 0.7, [](const Vec2&) { return false; }));
  EXPECT_DOUBLE_EQ(shut.b.x(), 0.4);
}

}  // namespace
}  // namespace zsn::scenes
