#include "sim/physics/robot_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "scenes/furnish/furnisher.h"
#include "scenes/grid/floor_grid.h"
#include "scenes/procgen/house_generator.h"
#include "core/rng.h"
#include "tests/scenes/fixtures.h"

namespace zsn::sim {
namespace {

TEST(RobotWorld, MovesAndTurnsByTheConventions) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  auto w = RobotWorld::Make(scenes::BuildHouseMesh(l), l);
  w->Reset({6.0, 1.5, 0.0});
  StepResult r = w->Act(api::Action::kMoveForward);
  EXPECT_FALSE(r.collided);
  EXPECT_NEAR(r.moved, 0.25, 0.005);
  EXPECT_NEAR(w->pose().x, 6.25, 0.005);
  EXPECT_NEAR(w->pose().y, 1.5, 1e-3);
  r = w->Act(api::Action::kTurnLeft);
  EXPECT_NEAR(r.turned, M_PI / 6, 0.01);
  EXPECT_NEAR(w->pose().yaw, M_PI / 6, 0.01);
  w->Act(api::Action::kTurnRight);
  w->Act(api::Action::kTurnRight);
  EXPECT_NEAR(w->pose().yaw, -M_PI / 6, 0.01);
  EXPECT_FALSE(w->Act(api::Action::kStop).collided);
}

TEST(RobotWorld, AWallStopsTheRobot) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  auto w = RobotWorld::Make(scenes::BuildHouseMesh(l), l);
  // East wall face at x = 7.95: the robot's front reaches it at x = 7.77.
  w->Reset({7.3, 1.5, 0.0});
  w->Act(api::Action::kMoveForward);
  const StepResult r = w->Act(api::Action::kMoveForward);
  EXPECT_TRUE(r.collided);
  EXPECT_LT(w->pose().x, 7.95 - 0.18 + 0.005);
  EXPECT_GT(w->pose().x, 7.95 - 0.18 - 0.03);
}

TEST(RobotWorld, SlidesAlongAWall) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  auto w = RobotWorld::Make(scenes::BuildHouseMesh(l), l);
  // Heading 60 degrees into the north wall (face y = 2.95) from close by.
  w->Reset({5.0, 2.70, M_PI / 3});
  const StepResult r = w->Act(api::Action::kMoveForward);
  EXPECT_TRUE(r.collided);
  EXPECT_LT(w->pose().y, 2.95 - 0.18 + 0.01);
  EXPECT_GT(w->pose().x - 5.0, 0.05);  // it slid along x
}

TEST(RobotWorld, BrushingAWallIsNoCollision) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  auto w = RobotWorld::Make(scenes::BuildHouseMesh(l), l);
  // Pressed against the north wall (face y = 2.95): turning in place and then
  // driving along the wall touch it but are not cut short.
  w->Reset({5.0, 2.70, M_PI / 2});
  w->Act(api::Action::kMoveForward);
  ASSERT_GT(w->pose().y, 2.95 - 0.18 - 0.03);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(w->Act(api::Action::kTurnRight).collided) << "turn " << i;
  const double x0 = w->pose().x;
  const StepResult r = w->Act(api::Action::kMoveForward);  // heading east, along the wall
  EXPECT_FALSE(r.collided);
  EXPECT_NEAR(w->pose().x - x0, 0.25, 0.025);
}

TEST(RobotWorld, FurnitureBlocks) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  auto w = RobotWorld::Make(scenes::BuildHouseMesh(l), l);
  // The bed spans x 0.1..2.1; from x = 2.5 facing west the robot stops at 2.28.
  w->Reset({2.5, 1.5, M_PI});
  w->Act(api::Action::kMoveForward);
  EXPECT_GT(w->pose().x, 2.1 + 0.18 - 0.01);
}

double SegmentDistance(const scenes::Vec2& p, const scenes::Vec2& a, const scenes::Vec2& b) {
  const scenes::Vec2 ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Exact clearance of a point from the walls (the mesh's wall boxes, which have
// the door openings cut) and the furniture boxes below the robot's top.
double Clearance(const scenes::Vec2& p, const scenes::HouseMesh& mesh, const scenes::Layout& l) {
  double best = 1e9;
  for (const scenes::MeshPart& part : mesh.parts) {
    if (part.kind != scenes::MeshKind::kWall) continue;
    for (size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      const auto& a = part.vertices[part.indices[i]];
      const auto& b = part.vertices[part.indices[i + 1]];
      const auto& c = part.vertices[part.indices[i + 2]];
      if (std::min({a.z(), b.z(), c.z()}) > 0.88f) continue;
      const scenes::Vec2 a2(a.x(), a.y()), b2(b.x(), b.y()), c2(c.x(), c.y());
      best = std::min({best, SegmentDistance(p, a2, b2), SegmentDistance(p, b2, c2), SegmentDistance(p, c2, a2)});
    }
  }
  for (const scenes::ObjectInstance& o : l.objects) {
    if (o.position.z() > 0.88) continue;
    const scenes::Polygon f = scenes::Footprint(o);
    if (scenes::Contains(f, p)) return 0.0;
    for (int k = 0; k < 4; ++k) best = std::min(best, SegmentDistance(p, f[k], f[(k + 1) % 4]));
  }
  return best;
}

TEST(RobotWorld, RandomDrivesNeverEndInsideAnObstacle) {
  scenes::Layout l = scenes::GenerateHouse(4);
  scenes::Furnish(l, 4);
  const scenes::HouseMesh mesh = scenes::BuildHouseMesh(l);
  auto w = RobotWorld::Make(mesh, l);
  const scenes::FloorGrid grid = scenes::FloorGrid::Rasterize(l);
  const cv::Mat nav = grid.Navigable(0.18);
  std::vector<cv::Point> cells;
  cv::findNonZero(nav, cells);
  ASSERT_FALSE(cells.empty());
  Rng rng(99);
  int collisions = 0;
  for (int drive = 0; drive < 1000; ++drive) {
    if (drive % 50 == 0) {
      const cv::Point c = cells[rng.Int(0, static_cast<int>(cells.size()) - 1)];
      const scenes::Vec2 p = grid.spec().Center(c.x, c.y);
      w->Reset({p.x(), p.y(), rng.Uniform(-M_PI, M_PI)});
    }
    const double u = rng.Uniform();
    const api::Action a = u < 0.6 ? api::Action::kMoveForward : u < 0.8 ? api::Action::kTurnLeft : api::Action::kTurnRight;
    collisions += w->Act(a).collided;
    const api::Pose p = w->pose();
    const cv::Point c = grid.spec().ToCell({p.x, p.y});
    ASSERT_TRUE(grid.spec().InBounds(c)) << "left the house at drive " << drive;
    // Inside the house, and the body (r = 0.18) overlaps no wall or furniture
    // by more than 5 mm.
    ASSERT_TRUE(grid.room().at<int>(c) >= 0 || grid.free().at<uint8_t>(c)) << "outside the house at drive " << drive;
    const double clearance = Clearance({p.x, p.y}, mesh, l);
    ASSERT_GT(clearance, 0.18 - 0.005) << "inside an obstacle at drive " << drive << " (" << p.x << ", " << p.y
                                      << "), clearance " << clearance;
  }
  EXPECT_GT(collisions, 50);  // the drives did run into things
}

}  // namespace
}  // namespace zsn::sim
