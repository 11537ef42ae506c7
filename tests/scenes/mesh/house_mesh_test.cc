#include "scenes/mesh/house_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "tests/scenes/fixtures.h"

namespace zsn::scenes {
namespace {

TEST(HouseMesh, TriangulatesAnL) {
  const Polygon ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const std::vector<uint32_t> tri = TriangulatePolygon(ell);
  ASSERT_EQ(tri.size(), 12u);  // n - 2 triangles
  double area = 0.0;
  for (size_t i = 0; i < tri.size(); i += 3) area += Area({ell[tri[i]], ell[tri[i + 1]], ell[tri[i + 2]]});
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(HouseMesh, BoxHasOutwardNormals) {
  MeshPart p;
  AppendBox(p, {1, 2, 0.5f}, {0.5f, 0.25f, 0.5f}, 0.0f);
  ASSERT_EQ(p.vertices.size(), 24u);
  ASSERT_EQ(p.triangles(), 12u);
  for (size_t i = 0; i < p.indices.size(); i += 3) {
    const Eigen::Vector3f a = p.vertices[p.indices[i]], b = p.vertices[p.indices[i + 1]], c = p.vertices[p.indices[i + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    EXPECT_GT(n.dot(a - Eigen::Vector3f(1, 2, 0.5f)), 0.0f);  // winding agrees with outward
    EXPECT_GT(n.normalized().dot(p.normals[p.indices[i]]), 0.99f);
  }
}

int part_count(const HouseMesh& m, const std::string& name) {
  return static_cast<int>(std::count_if(m.parts.begin(), m.parts.end(), [&](const MeshPart& p) { return p.name == name; }));
}

TEST(HouseMesh, WallsHaveTheirOpeningsCut) {
  const Layout l = testing::TwoRooms();
  const HouseMesh m = BuildHouseMesh(l);
  // 2 floors + 2 doorway floors + 2 ceilings + 5 walls + the closed front door + 1 bed.
  ASSERT_EQ(m.parts.size(), 13u);
  EXPECT_EQ(part_count(m, "door_1"), 1);
  auto part = [&](const std::string& name) -> const MeshPart& {
    for (const MeshPart& p : m.parts) {
      if (p.name == name) return p;
    }
    throw std::runtime_error(name);
  };
  // The partition wall (x = 4) with a door from y = 1 to 2: below-door piece is
  // empty, so: solid before, lintel, solid after = 3 boxes.
  EXPECT_EQ(part("wall_4").triangles(), 3u * 12u);
  // The south wall has the front door: 3 boxes. The north wall has a window: 4.
  EXPECT_EQ(part("wall_0").triangles(), 3u * 12u);
  EXPECT_EQ(part("wall_2").triangles(), 4u * 12u);
  EXPECT_EQ(part("wall_1").triangles(), 12u);
  // No wall vertex inside the door opening below the lintel.
  for (const auto& v : part("wall_4").vertices) {
    const bool in_opening = v.y() > 1.001f && v.y() < 1.999f && v.z() < 2.099f;
    EXPECT_FALSE(in_opening);
  }
  EXPECT_EQ(part("object_1").instance_id, 1);
  EXPECT_EQ(part("object_1").kind, MeshKind::kObject);
  EXPECT_EQ(part("floor_1").room, 1);
}

// Two wall pieces on one line (x = 4), the door drawn into the longer: the
// door is a passage through the building, so both are cut (RPLAN leaves such
// pairs where neighbouring rooms' edges differ in length).
TEST(HouseMesh, ADoorCutsEveryWallItPassesThrough) {
  Layout l = testing::TwoRooms();
  Wall extra;
  extra.id = static_cast<int>(l.walls.size());
  extra.a = Vec2(4.0, 0.5);
  extra.b = Vec2(4.0, 2.5);
  extra.thickness = 0.1;
  l.walls.push_back(extra);
  const HouseMesh mesh = BuildHouseMesh(l);
  const std::string name = "wall_" + std::to_string(extra.id);
  const auto part = std::find_if(mesh.parts.begin(), mesh.parts.end(), [&](const MeshPart& p) { return p.name == name; });
  ASSERT_NE(part, mesh.parts.end());
  // The door spans y 1..2 up to 2.1 m: no box of the extra wall reaches into it.
  for (size_t i = 0; i + 2 < part->indices.size(); i += 3) {
    float y0 = 1e9f, y1 = -1e9f, z0 = 1e9f;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& v = part->vertices[part->indices[i + k]];
      y0 = std::min(y0, v.y());
      y1 = std::max(y1, v.y());
      z0 = std::min(z0, v.z());
    }
    const bool in_doorway = y1 > 1.0f + 1e-3f && y0 < 2.0f - 1e-3f && z0 < 2.1f - 1e-3f;
    EXPECT_FALSE(in_doorway) << "triangle " << i / 3 << " y " << y0 << ".." << y1 << " z from " << z0;
  }
}

}  // namespace
}  // namespace zsn::scenes
