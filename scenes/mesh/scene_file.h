// Scene files: a mesh any assimp format can hold (zsonbench writes binary glTF,
// `.glb`) plus a `.scene.json` sidecar with the semantics: the layout (rooms,
// walls, doors, objects), which mesh node is what (floor / ceiling / wall /
// object, room, instance id, category), bounds and counts. docs/scene-format.md.
//
// glTF is y-up: the mesh stores plan (x, y, z) as (x, z, -y). A sidecar names
// the axis convention of its mesh ("up": "y" or "z"), so a user's OBJ in z-up
// metres loads too.
#pragma once

#include <string>
#include <vector>

#include "scenes/layout/layout.h"
#include "scenes/mesh/house_mesh.h"

namespace zsn::scenes {

inline constexpr const char* kSceneFormat = "zsonbench-scene";
inline constexpr int kSceneVersion = 1;

struct SceneNode {
  std::string name;
  MeshKind kind = MeshKind::kWall;
  int room = -1;
  int instance_id = 0;
  std::string category;  // objects only
  size_t vertices = 0;
  size_t triangles = 0;
};

// What a loaded scene holds: the semantics and the geometry in the plan frame.
struct SceneFile {
  Layout layout;
  std::vector<SceneNode> nodes;
  HouseMesh mesh;  // parts in node order, plan frame
  Vec3 bounds_min = Vec3::Zero();
  Vec3 bounds_max = Vec3::Zero();
};

// Writes `<stem>.glb` and `<stem>.scene.json` (atomically: temporary files
// renamed into place). Returns the sidecar path.
std::string ExportScene(const std::string& stem, const Layout& layout, const HouseMesh& mesh);

// Reads a sidecar and the mesh it names (any format assimp reads). Throws
// FormatError / IoError naming the file and the problem: a missing mesh, one
// assimp rejects, a node the sidecar names that the mesh lacks, counts that
// disagree.
SceneFile LoadScene(const std::string& sidecar_path);

// The assimp version linked ("5.2.5"), for run.json.
std::string AssimpVersion();

}  // namespace zsn::scenes
