// Floor plans (scenes::Layout) rasterised to room-type grids: the training
// side of the diffusion model (the agent's runtime never reads layouts).
#pragma once

#include <limits>

#include "agent/diffusion/plan_grid.h"
#include "scenes/layout/layout.h"

namespace zsn::agent::diffusion {

struct RasterizeOptions {
  int size = kGridSize;
  double cell = kCellSize;
  // Plan point at the grid's centre; NaN = the centre of the house's bounds.
  scenes::Vec2 center = scenes::Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  int supersample = 5;  // rooms are rasterised at cell / supersample and voted
};

// Walls are their centre lines drawn one cell wide (8-connected, so rooms stay
// closed) plus every cell that is mostly wall at the fine resolution; doors are
// their centre segments drawn over the walls; every other cell takes the room
// type covering most of it, or outside. A house larger than the grid is cut to
// the window around `center`.
PlanGrid Rasterize(const scenes::Layout& layout, const RasterizeOptions& options = {});

}  // namespace zsn::agent::diffusion
