#include "sim/env/scene_model.h"

#include "scenes/mesh/scene_file.h"

namespace zsn::sim {

std::shared_ptr<const SceneModel> SceneModel::Load(const std::string& sidecar, const NavConfig& nav) {
  scenes::SceneFile file = scenes::LoadScene(sidecar);
  return FromLayout(std::move(file.layout), std::move(file.mesh), nav, sidecar);
}

std::shared_ptr<const SceneModel> SceneModel::FromLayout(scenes::Layout layout, scenes::HouseMesh mesh,
                                                         const NavConfig& nav, std::string path) {
  auto m = std::shared_ptr<SceneModel>(new SceneModel());
  m->path_ = path.empty() ? layout.name : std::move(path);
  m->nav_ = NavGrid::Build(layout, mesh, nav);
  m->layout_ = std::move(layout);
  m->mesh_ = std::move(mesh);
  return m;
}

std::optional<api::ObjectCategory> SceneModel::CategoryOf(int instance_id) const {
  for (const scenes::ObjectInstance& o : layout_.objects) {
    if (o.id == instance_id) return o.category;
  }
  return std::nullopt;
}

}  // namespace zsn::sim
