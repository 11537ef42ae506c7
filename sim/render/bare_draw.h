// The bare limit the renderer is measured against (benchmark/micro): the same
// triangles drawn by an OSMesa GL 4.5 context with a position-only vertex
// stream and a constant-colour shader, then the same colour and depth
// readbacks, nothing else. Not for observations.
#pragma once

#include <memory>

#include "scenes/mesh/house_mesh.h"
#include "sim/api/types.h"

namespace zsn::sim {

class BareDraw {
 public:
  static std::unique_ptr<BareDraw> Make(const scenes::HouseMesh& mesh, const api::SensorSpec& sensor);
  ~BareDraw();
  void Draw(const api::Pose& pose);  // draw + glReadPixels of RGBA and depth
  size_t triangles() const;

 private:
  struct Impl;
  explicit BareDraw(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace zsn::sim
