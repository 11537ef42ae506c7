// What the EAM hands the floor-plan inpainter: its room-type map resampled to
// the model's grid (64 x 64 cells of 0.25 m, row 0 north; plan_window.h).
// One function for the agent (EnvironmentalAttributesMap::Predict) and for the
// harness that builds the inpainter's training pairs and scores it, so the
// model is trained on exactly what it is given.
//
// A model cell is
//   wall      if an EAM cell under it is a wall: an obstacle on the occupancy
//             map that was seen at wall height (a depth point between
//             kWallBand's heights: above furniture, below the ceiling), or an
//             obstacle in a thin straight run (at most `thin` cells across one
//             direction and at least `long_run` cells along the perpendicular
//             one; a diagonal run is also thin along both axes): a wall seen
//             from one side; and where two walls meet (an obstacle with a
//             wall beside it along x and one along y). Furniture is thicker
//             or shorter, and a block's corners and faces are not walls;
//   a room    when typed seen cells cover at least half of it (their majority);
//   unknown   otherwise (unseen, untyped, furniture).
#pragma once

#include <Eigen/Core>

#include "agent/diffusion/plan_grid.h"
#include "agent/eam/plan_window.h"
#include "agent/api/room_type_map.h"

namespace zsn::agent::eam {

struct WallRule {
  int thin = 2;       // cells across at most
  int long_run = 6;   // cells along at least (1.2 m at 0.2 m)
  bool tall = true;   // an obstacle seen at wall height is a wall
};

// Heights (m above the floor) at which a depth point marks its cell as wall:
// above the tallest furniture (wardrobes, 2.0 m), below the ceiling (2.6 m in
// the procedural houses, 2.5 m in the imported R2V plans), with room for the
// depth noise on both sides.
inline constexpr double kWallBandLow = 2.1, kWallBandHigh = 2.35;

// The window the EAM predicts in: centred on the seen part when it fits the
// model's 16 m, else on the robot. `size` and `cell` are the model's.
// With `on_robot` the window is always centred on the robot (the frontiers
// near it, whose regions MHR weighs, lie inside it).
PlanWindow InpainterWindow(const RoomTypeMap& map, const Eigen::Vector2d& robot, int size, double cell,
                           bool on_robot = false);

// Per cell of `map`, 1 where it counts as a wall by the rule above.
std::vector<uint8_t> WallCells(const RoomTypeMap& map, const WallRule& rule = {});

// The inpainter's input on `window` (classes where known, diffusion::kUnknown elsewhere).
diffusion::PlanGrid InpainterInput(const RoomTypeMap& map, const PlanWindow& window, const WallRule& rule = {});

}  // namespace zsn::agent::eam
