// Triangle meshes of a furnished house, in the plan frame (metres, z up): a
// floor and a ceiling per room, floor under each doorway ("floor_door_<id>"),
// walls as boxes with their door and window openings cut out (lintels above
// doors, wall below and above windows), a closed leaf in each door to the
// outside (kind wall, "door_<id>"), and one mesh per furniture instance (its
// Sweet Home 3D model, or a box of its size). Each mesh carries what it is
// (floor / ceiling / wall / object), its room or instance id and a colour, so
// the renderer can write instance ids.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "scenes/layout/layout.h"

namespace zsn::scenes {

enum class MeshKind { kFloor, kCeiling, kWall, kObject };
std::string_view MeshKindName(MeshKind kind);

struct MeshPart {
  std::string name;   // unique node name: "floor_3", "wall_12", "door_2", "object_7"
  MeshKind kind = MeshKind::kWall;
  int room = -1;        // floors, ceilings, objects
  int instance_id = 0;  // objects: the layout's instance id
  Eigen::Vector3f colour = Eigen::Vector3f::Ones();  // linear RGB 0..1
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside
  size_t triangles() const { return indices.size() / 3; }
};

struct HouseMesh {
  std::vector<MeshPart> parts;
  size_t triangles() const;
  size_t vertices() const;
};

class FurnitureCatalog;

struct HouseMeshOptions {
  bool ceilings = true;
  // Where objects whose mesh is "sh3f:..." find their models; null: boxes.
  const FurnitureCatalog* models = nullptr;
  // Triangles for the whole house: what the structure leaves is shared equally
  // by the modelled pieces, each simplified to its share (at least 12).
  size_t triangle_budget = 60000;
};

HouseMesh BuildHouseMesh(const Layout& layout, const HouseMeshOptions& options = {});

// Appends an axis box of half extents `half`, turned by yaw about z and moved to
// `centre`, with outward normals (24 vertices, 12 triangles).
void AppendBox(MeshPart& part, const Eigen::Vector3f& centre, const Eigen::Vector3f& half, float yaw);

// Ear-clipping triangulation of a simple polygon (either winding); indices into it.
std::vector<uint32_t> TriangulatePolygon(const Polygon& polygon);

}  // namespace zsn::scenes
