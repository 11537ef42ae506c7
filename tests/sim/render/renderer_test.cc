#include "sim/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

#include "scenes/furnish/furnisher.h"
#include "scenes/mesh/house_mesh.h"
#include "scenes/procgen/house_generator.h"
#include "tests/scenes/fixtures.h"

namespace zsn::sim {
namespace {

// The inline two-room house: bedroom [0.05, 3.95] x [0.05, 2.95], a bed
// (instance 1) centred at (1.1, 1.5), 2.0 x 1.6 x 0.6.
scenes::HouseMesh TwoRoomMesh() { return scenes::BuildHouseMesh(scenes::testing::TwoRooms()); }

RendererConfig Config(int w = 160, int h = 120) {
  RendererConfig c;
  c.sensor.width = w;
  c.sensor.height = h;
  return c;
}

TEST(Renderer, DepthOfAWallTwoMetresAhead) {
  auto r = Renderer::Make(TwoRoomMesh(), Config());
  Frame obs;
  // Facing +x from x = 1.95: the partition wall's face is at x = 3.95, 2.0 m ahead.
  // (y = 2.6 keeps the bed out of view below the centre row.)
  r->Render({1.95, 2.6, 0.0}, &obs);
  ASSERT_EQ(obs.depth.width, 160);
  ASSERT_EQ(obs.depth.height, 120);
  EXPECT_NEAR(obs.depth.at(60, 80), 2.0, 0.01);
  // Depth is along the axis, not along the ray: 6 degrees to the left (column
  // 70; the side wall at y = 2.95 is further off) the wall is still 2.0 m away.
  EXPECT_NEAR(obs.depth.at(60, 70), 2.0, 0.01);
  // Too close is clamped to the minimum.
  r->Render({3.7, 2.6, 0.0}, &obs);
  EXPECT_FLOAT_EQ(obs.depth.at(60, 80), 0.5f);
}

TEST(Renderer, InstanceIdOfTheObjectInFront) {
  auto r = Renderer::Make(TwoRoomMesh(), Config());
  Frame obs;
  // Standing at (3.5, 1.5) facing -x, looking down at the bed is not possible
  // (level camera at 0.88 m), but the bed top at 0.6 m fills the lower centre.
  r->Render({3.5, 1.5, M_PI}, &obs);
  EXPECT_EQ(obs.instance.at(100, 80), 1u);
  // The wall behind the bed at the centre row is structure.
  EXPECT_EQ(obs.instance.at(40, 80), 0u);
}

TEST(Renderer, AViewOfARoomIsNotBlank) {
  auto r = Renderer::Make(TwoRoomMesh(), Config(640, 480));
  Frame obs;
  r->Render({4.6, 0.6, 0.5}, &obs);  // across the living room to its far corner
  ASSERT_EQ(obs.rgb.data.size(), 640u * 480u * 3u);
  std::set<int> colours;
  bool sky = false;
  for (size_t i = 0; i < obs.rgb.data.size(); i += 3) {
    const int c = obs.rgb.data[i] << 16 | obs.rgb.data[i + 1] << 8 | obs.rgb.data[i + 2];
    colours.insert(c);
    sky |= c == (191 << 16 | 204 << 8 | 217);  // the clear colour: nothing drawn
  }
  EXPECT_GE(colours.size(), 3u);
  EXPECT_FALSE(sky);  // a closed room: every pixel hits a surface
  // The floor (bottom row) and the far wall (centre) differ.
  EXPECT_NE(obs.rgb.at(479, 320, 1), obs.rgb.at(240, 320, 1));
}

TEST(Renderer, ParallelContextsAgree) {
  const scenes::HouseMesh mesh = TwoRoomMesh();
  Frame a, b;
  std::thread t1([&] { Renderer::Make(mesh, Config())->Render({1.95, 2.6, 0.0}, &a); });
  std::thread t2([&] { Renderer::Make(mesh, Config())->Render({1.95, 2.6, 0.0}, &b); });
  t1.join();
  t2.join();
  EXPECT_EQ(a.rgb.data, b.rgb.data);
  EXPECT_EQ(a.depth.data, b.depth.data);
  EXPECT_NEAR(a.depth.at(60, 80), 2.0, 0.01);
}

// Culling leaves out only parts that could give no fragment, in the buffer's
// order: every image is the same byte for byte as the draw of everything, from
// views all over a furnished generated house (each room's centre, 8 headings).
TEST(Renderer, CullingGivesTheSameImagesAsDrawingEverything) {
  scenes::Layout layout = scenes::GenerateHouse(1002);
  scenes::Furnish(layout, 1002);
  const scenes::HouseMesh mesh = scenes::BuildHouseMesh(layout);
  RendererConfig all = Config();
  all.cull = false;
  auto culled = Renderer::Make(mesh, Config());
  auto full = Renderer::Make(mesh, all);
  ASSERT_TRUE(culled->config().cull);
  size_t views = 0, fewer = 0;
  for (const scenes::Room& room : layout.rooms) {
    scenes::Vec2 c(0, 0);
    for (const scenes::Vec2& p : room.polygon) c += p;
    c /= static_cast<double>(room.polygon.size());
    for (int k = 0; k < 8; ++k) {
      const api::Pose pose{c.x(), c.y(), 0.3 + k * M_PI / 4};
      Frame a, b;
      culled->Render(pose, &a);
      full->Render(pose, &b);
      ASSERT_EQ(a.rgb.data, b.rgb.data) << room.id << " " << k;
      ASSERT_EQ(a.instance.data, b.instance.data) << room.id << " " << k;
      ASSERT_EQ(a.depth.data, b.depth.data) << room.id << " " << k;
      EXPECT_EQ(full->drawn_triangles(), full->triangles());
      ++views;
      fewer += culled->drawn_triangles() < culled->triangles() / 2;
    }
  }
  EXPECT_GE(views, 40u);
  EXPECT_GE(fewer, views / 2);  // most views draw less than half the house
}

TEST(Renderer, BadSizesAreErrors) {
  EXPECT_ANY_THROW(Renderer::Make(TwoRoomMesh(), Config(0, 120)));
}

}  // namespace
}  // namespace zsn::sim
