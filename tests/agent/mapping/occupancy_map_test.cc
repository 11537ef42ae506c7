#include "agent/mapping/occupancy_map.h"

#include <gtest/gtest.h>

#include "agent/mapping/frontiers.h"
#include "scenes/furnish/furnisher.h"
#include "scenes/procgen/house_generator.h"
#include "core/rng.h"
#include "sim/env/env.h"
#include "tests/scenes/fixtures.h"

namespace zsn::agent {
namespace {

// The two-room house, seen by the simulator: bedroom x 0..4, living room x 4..8,
// a 1 m door in the partition wall at y 1..2.
struct World {
  std::shared_ptr<const sim::SceneModel> scene;
  std::unique_ptr<sim::Env> env;
  World() {
    const scenes::Layout l = scenes::testing::TwoRooms();
    scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
    env = std::make_unique<sim::Env>(scene, sim::EnvConfig{});
  }
};

TEST(OccupancyMap, PointCloudLiesOnTheWall) {
  World s;
  sim::Episode e;
  e.start = {6.0, 2.5, M_PI};  // facing west, the partition wall's face at x = 4.05, 1.95 m ahead
  const api::Observation o = s.env->Reset(e);
  const auto cloud = OccupancyMap::PointCloud(o, api::SensorSpec{}, 4);
  ASSERT_GT(cloud.size(), 500u);
  // Points at the camera's height straight ahead are on the wall face.
  int on_wall = 0;
  for (const auto& p : cloud) {
    if (std::abs(p.z() - 0.88) < 0.1 && std::abs(p.y() - 2.5) < 0.3) on_wall += std::abs(p.x() - 4.05) < 0.03;
  }
  EXPECT_GT(on_wall, 3);
}

// The depth contract: a wall nearer than min_depth reads as min_depth
// (clamped). Taken as a hit 0.5 m away it would carve free space through the
// wall and mark an obstacle in the room behind it; a too-near reading is no
// surface at a known distance, so the frame adds nothing there.
TEST(OccupancyMap, TooNearReadingsCarveNothingThroughTheWall) {
  World s;
  sim::Episode e;
  e.start = {4.35, 2.5, M_PI};  // facing west, the partition wall's face (x = 4.05) 0.3 m ahead
  const api::Observation o = s.env->Reset(e);
  const api::SensorSpec sensor;
  int clamped = 0;
  for (float z : o.depth.data) clamped += z <= sensor.min_depth + 1e-4;
  ASSERT_GT(clamped, static_cast<int>(o.depth.data.size() * 9 / 10));  // nearly the whole frame
  OccupancyMap map(o.pose);
  map.Integrate(o, sensor);
  const cv::Mat& g = map.grid();
  auto at = [&](double x, double y) { return static_cast<Cell>(g.at<uint8_t>(map.ToCell(x, y))); };
  EXPECT_NE(at(4.05, 2.55), Cell::kFree);      // the wall itself
  EXPECT_EQ(at(3.85, 2.55), Cell::kUnknown);   // 0.5 m ahead: behind the wall, in the bedroom
  EXPECT_EQ(at(3.75, 2.45), Cell::kUnknown);
  EXPECT_TRUE(OccupancyMap::PointCloud(o, sensor, 4).size() < 100u);  // clamped readings are no points
}

TEST(OccupancyMap, LooksAroundAndMapsTheRoom) {
  World s;
  sim::Episode e;
  e.start = {6.0, 1.5, 0.0};
  api::Observation o = s.env->Reset(e);
  OccupancyMap map(o.pose);
  const api::SensorSpec sensor;
  for (int i = 0; i < 12; ++i) {  // a full turn
    map.Integrate(o, sensor);
    o = s.env->Step(api::Action::kTurnLeft);
  }
  const cv::Mat& g = map.grid();
  auto at = [&](double x, double y) { return static_cast<Cell>(g.at<uint8_t>(map.ToCell(x, y))); };
  EXPECT_EQ(at(6.0, 1.5), Cell::kFree);        // where it stands
  EXPECT_EQ(at(7.0, 2.5), Cell::kFree);        // open floor of the living room
  // (Cell centres: the map's cells are 0.1 m, edges on multiples of 0.1 m.)
  EXPECT_EQ(at(4.05, 0.55), Cell::kObstacle);  // the partition wall (face at x = 4.05)
  EXPECT_EQ(at(7.95, 1.55), Cell::kObstacle);  // the east wall (face at x = 7.95)
  EXPECT_EQ(at(4.05, 1.55), Cell::kFree);      // the doorway
  EXPECT_EQ(at(2.0, 0.3), Cell::kUnknown);     // behind the partition, out of sight
  EXPECT_EQ(at(6.0, -1.0), Cell::kUnknown);    // outside
  EXPECT_GT(map.octree_leaves(), 100u);

  // The door is the way on: a frontier in the bedroom, seen through the door,
  // with a waypoint the robot can reach.
  const auto frontiers = FindFrontiers(map, o.pose);
  ASSERT_FALSE(frontiers.empty());
  bool through_door = false;
  for (const Frontier& f : frontiers) {
    EXPECT_GE(f.size(), 5u);
    EXPECT_TRUE(Traversable(map, 0.18).at<uint8_t>(f.waypoint_cell));
    EXPECT_GT(f.path_length, 0.0);
    bool in_bedroom = true;
    for (const cv::Point& c : f.cells) in_bedroom &= map.Center(c).x() < 4.0;  // wall cells start at 4.0
    through_door |= in_bedroom;
  }
  EXPECT_TRUE(through_door);
  // Nearest path first.
  for (size_t i = 1; i < frontiers.size(); ++i) EXPECT_LE(frontiers[i - 1].path_length, frontiers[i].path_length);
}

TEST(OccupancyMap, WindowedProjectionEqualsProjectingTheWholeTree) {
  // A drive through the door into the other room: after every frame the map
  // re-projected around the robot is the map re-projected from the whole octree.
  World s;
  sim::Episode e;
  e.start = {6.0, 1.5, M_PI};
  api::Observation o = s.env->Reset(e);
  OccupancyMapConfig whole_config;
  whole_config.project_window = false;
  OccupancyMap windowed(o.pose), whole(o.pose, whole_config);
  const api::SensorSpec sensor;
  const std::string actions = "LLLLLLLLLLLLFFFFFFFFRRFFFLLLLLLFFFFF";
  for (size_t i = 0; i <= actions.size(); ++i) {
    windowed.Integrate(o, sensor);
    whole.Integrate(o, sensor);
    if (i == 20) {
      windowed.MarkBump(o.pose, 0.18);
      whole.MarkBump(o.pose, 0.18);
    }
    ASSERT_EQ(cv::countNonZero(windowed.grid() != whole.grid()), 0) << "after frame " << i;
    if (i < actions.size()) o = s.env->Step(*api::ActionFromLetter(actions[i]));
  }
  EXPECT_GT(cv::countNonZero(windowed.grid() == static_cast<int>(Cell::kFree)), 1000);
}

// The grid kept from the octree's changes as they are made is the grid
// re-projected from the octree's leaves, cell for cell, after every frame of a
// 300-step seeded random walk through a furnished generated house (bumps and
// slides marked as the loop marks them), the grid read every frame or every
// third one (the windows then pile up before they are projected).
TEST(OccupancyMap, IncrementalProjectionEqualsReprojectingTheOctree) {
  scenes::Layout layout = scenes::GenerateHouse(1002);
  scenes::Furnish(layout, 1002);
  auto scene = sim::SceneModel::FromLayout(layout, scenes::BuildHouseMesh(layout));
  std::vector<cv::Point> cells;
  cv::findNonZero(scene->nav().navigable(), cells);
  ASSERT_FALSE(cells.empty());
  for (const int read_every : {1, 3}) {
    sim::EnvConfig ec;
    ec.max_steps = 1000;
    sim::Env env(scene, ec);
    sim::Episode e;
    const scenes::Vec2 p = scene->nav().spec().Center(cells[cells.size() / 3].x, cells[cells.size() / 3].y);
    e.start = {p.x(), p.y(), 0.5};
    api::Observation o = env.Reset(e);
    OccupancyMapConfig reference_config;
    reference_config.incremental = false;
    OccupancyMap incremental(o.pose), reference(o.pose, reference_config);
    ASSERT_TRUE(incremental.config().incremental);
    const api::SensorSpec sensor;
    Rng rng(7);
    int bumps = 0;
    for (int i = 0; i < 300; ++i) {
      incremental.Integrate(o, sensor);
      reference.Integrate(o, sensor);
      if (i % read_every == 0) {
        ASSERT_EQ(cv::countNonZero(incremental.grid() != reference.grid()), 0) << "after frame " << i;
        ASSERT_EQ(incremental.known_bounds(), reference.known_bounds()) << "after frame " << i;
      }
      const double u = rng.Uniform();
      const api::Action a = u < 0.6 ? api::Action::kMoveForward : u < 0.8 ? api::Action::kTurnLeft : api::Action::kTurnRight;
      const api::Pose before = o.pose;
      o = env.Step(a);
      if (a == api::Action::kMoveForward && o.collided) {
        incremental.MarkCollision(before, o.pose, 0.18);
        reference.MarkCollision(before, o.pose, 0.18);
        ++bumps;
      }
      incremental.MarkVisited(o.pose);
      reference.MarkVisited(o.pose);
    }
    ASSERT_EQ(cv::countNonZero(incremental.grid() != reference.grid()), 0);
    EXPECT_EQ(incremental.octree_leaves(), reference.octree_leaves());
    EXPECT_GT(bumps, 3);
    EXPECT_GT(cv::countNonZero(incremental.grid() == static_cast<int>(Cell::kObstacle)), 200);
    EXPECT_GT(cv::countNonZero(incremental.grid() == static_cast<int>(Cell::kFree)), 1000);
  }
}

TEST(OccupancyMap, ABumpIsAnObstacleThatLaterFramesKeep) {
  // Facing east at (6, 2.5): the floor just ahead is free after a look, the
  // camera cannot see it from this close, and a bump marks it blocked.
  World s;
  sim::Episode e;
  e.start = {6.0, 2.5, 0.0};
  api::Observation o = s.env->Reset(e);
  OccupancyMap map(o.pose);
  const api::SensorSpec sensor;
  for (int i = 0; i < 12; ++i) {
    map.Integrate(o, sensor);
    o = s.env->Step(api::Action::kTurnLeft);
  }
  auto at = [&](double x, double y) { return static_cast<Cell>(map.grid().at<uint8_t>(map.ToCell(x, y))); };
  const api::Pose east{6.0, 2.5, 0.0};
  ASSERT_EQ(at(6.23, 2.5), Cell::kFree);
  map.MarkBump(east, 0.18);
  EXPECT_EQ(at(6.23, 2.5), Cell::kObstacle);             // straight ahead, body radius + half a cell
  EXPECT_EQ(at(6.0 + 0.23 * std::cos(M_PI / 6), 2.5 + 0.23 * std::sin(M_PI / 6)), Cell::kObstacle);  // 30 degrees aside
  EXPECT_EQ(at(5.77, 2.5), Cell::kFree);                 // not behind
  map.Integrate(o, sensor);                              // frames that see free space there do not clear it
  EXPECT_EQ(at(6.23, 2.5), Cell::kObstacle);
  EXPECT_FALSE(Traversable(map, 0.18).at<uint8_t>(map.ToCell(6.0, 2.5)));
}

// A forward step that slid along a wall (the robot went on, pushed aside)
// marks the wall's side, not the way ahead: marking ahead closed open
// doorways and corridors on the map after every graze.
TEST(OccupancyMap, ASlideMarksTheSideItSlidAlongNotTheWayAhead) {
  OccupancyMap map(api::Pose{0.0, 0.0, 0.0});
  auto at = [&](double x, double y) { return static_cast<Cell>(map.grid().at<uint8_t>(map.ToCell(x, y))); };
  // Heading 30 degrees left of +x, slid along +x (a wall on its left, at y = 0.2).
  const api::Pose before{0.0, 0.0, M_PI / 6}, after{0.2, 0.0, M_PI / 6};
  map.MarkCollision(before, after, 0.18);
  EXPECT_EQ(at(0.2, 0.23), Cell::kObstacle);  // across the slide, on the heading's side
  EXPECT_NE(at(0.43, 0.0), Cell::kObstacle);        // the way on stays open (a bump ahead marked it)
  EXPECT_NE(at(0.43, 0.04), Cell::kObstacle);
  EXPECT_NE(at(0.2, -0.23), Cell::kObstacle);        // not the other side
  // Stopped (hardly moved): the bump is ahead, as MarkBump.
  OccupancyMap stopped(api::Pose{0.0, 0.0, 0.0});
  stopped.MarkCollision(api::Pose{0.0, 0.0, 0.0}, api::Pose{0.02, 0.0, 0.0}, 0.18);
  EXPECT_EQ(static_cast<Cell>(stopped.grid().at<uint8_t>(stopped.ToCell(0.25, 0.0))), Cell::kObstacle);
}

}  // namespace
}  // namespace zsn::agent
