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

}  // namespace
}  // namespace zsn::scenes
