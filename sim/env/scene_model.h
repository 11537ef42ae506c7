// The immutable model of one scene, loaded once and shared read-only by every
// worker (MuJoCo's mjModel): the layout, the triangle meshes and the
// ground-truth navigation grid. Per-episode state lives in Env.
#pragma once

#include <memory>
#include <string>

#include "scenes/layout/layout.h"
#include "scenes/mesh/house_mesh.h"
#include "sim/nav/nav_grid.h"

namespace zsn::sim {

class SceneModel {
 public:
  // A scene file (`.scene.json` with its mesh); errors name the file.
  static std::shared_ptr<const SceneModel> Load(const std::string& sidecar, const NavConfig& nav = {});
  static std::shared_ptr<const SceneModel> FromLayout(scenes::Layout layout, scenes::HouseMesh mesh,
                                                      const NavConfig& nav = {}, std::string path = "");

  const std::string& path() const { return path_; }
  const scenes::Layout& layout() const { return layout_; }
  const scenes::HouseMesh& mesh() const { return mesh_; }
  const NavGrid& nav() const { return nav_; }
  // The category of an instance id; nullopt for 0 or an unknown id.
  std::optional<api::ObjectCategory> CategoryOf(int instance_id) const;

 private:
  std::string path_;
  scenes::Layout layout_;
  scenes::HouseMesh mesh_;
  NavGrid nav_;
};

}  // namespace zsn::sim
