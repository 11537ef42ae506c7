#include "sim/nav/nav_grid.h"

#include <gtest/gtest.h>

#include <limits>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "tests/scenes/fixtures.h"

namespace zsn::sim {
namespace {

class NavGridTest : public ::testing::Test {
 protected:
  void SetUp() override {
    layout_ = scenes::testing::TwoRooms();
    nav_ = NavGrid::Build(layout_, scenes::BuildHouseMesh(layout_));
  }
  scenes::Layout layout_;
  NavGrid nav_;
};

TEST_F(NavGridTest, NavigableKeepsTheRobotClear) {
  EXPECT_TRUE(nav_.Navigable(6.0, 1.5));
  EXPECT_TRUE(nav_.Navigable(4.0, 1.5));    // the 1 m door
  EXPECT_FALSE(nav_.Navigable(4.0, 0.5));   // the partition wall
  EXPECT_FALSE(nav_.Navigable(1.0, 1.5));   // on the bed
  EXPECT_FALSE(nav_.Navigable(6.0, 0.15));  // 10 cm from the south wall's face
  EXPECT_FALSE(nav_.Navigable(6.5, -0.3));  // outside, past the (closed) front door
  EXPECT_EQ(nav_.room_type().at<int>(nav_.spec().ToCell({2.0, 0.3})), static_cast<int>(api::RoomType::kBedroom));
  EXPECT_EQ(nav_.room_type().at<int>(nav_.spec().ToCell({6.0, 2.0})), static_cast<int>(api::RoomType::kLivingRoom));
}

TEST_F(NavGridTest, ViewPointsAreNearVisibleAndNavigable) {
  const auto& vps = nav_.ViewPoints(1);
  ASSERT_FALSE(vps.empty());
  for (const cv::Point& c : vps) {
    const scenes::Vec2 p = nav_.spec().Center(c.x, c.y);
    EXPECT_TRUE(nav_.Navigable(p.x(), p.y()));
    // Within 1 m (plus a cell) of the bed's footprint x 0.1..2.1, y 0.7..2.3.
    const double dx = std::max({0.1 - p.x(), 0.0, p.x() - 2.1});
    const double dy = std::max({0.7 - p.y(), 0.0, p.y() - 2.3});
    EXPECT_LE(std::hypot(dx, dy), 1.0 + 0.08);
    EXPECT_LT(p.x(), 4.0);  // none behind the partition wall
  }
  EXPECT_TRUE(nav_.ViewPoints(99).empty());
}

TEST_F(NavGridTest, GeodesicThroughTheDoor) {
  // From (6, 1.5) straight west through the door (y 1..2) to the nearest view
  // point, 1 m east of the bed's east side (x = 3.1): 2.9 m.
  EXPECT_NEAR(nav_.GeodesicToCategory(6.0, 1.5, api::ObjectCategory::kBed), 2.9, 0.1);
  // From the far corner of the living room the straight line to the nearest
  // view point crosses the partition above the door (y > 2): the path bends
  // through the door, longer than that line, but by less than a tenth (an
  // any-angle path, not 8-connected steps, which were up to 8% long).
  const double g = nav_.GeodesicToCategory(7.6, 2.6, api::ObjectCategory::kBed);
  double straight = std::numeric_limits<double>::infinity();
  for (const cv::Point& c : nav_.ViewPoints(1)) {
    const scenes::Vec2 p = nav_.spec().Center(c.x, c.y);
    straight = std::min(straight, std::hypot(7.6 - p.x(), 2.6 - p.y()));
  }
  EXPECT_GT(g, straight + 0.01);
  EXPECT_LT(g, 1.1 * straight);
  EXPECT_TRUE(std::isinf(nav_.GeodesicToCategory(6.0, 1.5, api::ObjectCategory::kToilet)));
}

TEST(NavGrid, ASceneWithoutAFloorIsAnError) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  scenes::HouseMesh m = scenes::BuildHouseMesh(l);
  m.parts.erase(std::remove_if(m.parts.begin(), m.parts.end(),
                               [](const scenes::MeshPart& p) { return p.kind == scenes::MeshKind::kFloor; }),
                m.parts.end());
  try {
    NavGrid::Build(l, m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("two_rooms: the scene has no floor"), std::string::npos);
  }
}

}  // namespace
}  // namespace zsn::sim
