// Places furniture in a layout's rooms from the priors: for each room, each
// piece appears with its probability (up to its count), and is put against a
// wall, into a corner, in the middle, on a wall or on top of another piece as
// the priors say. A placement is kept only if the footprint lies inside the
// room, overlaps no wall, furniture or door clearance zone, and every room stays
// reachable for a robot of the given radius, with no pocket of floor cut off.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "scenes/furnish/priors.h"
#include "scenes/layout/layout.h"

namespace zsn::scenes {

struct FurnishConfig {
  double robot_radius = 0.18;
  double door_clearance = 0.8;  // metres kept free either side of a door
  double wall_gap = 0.02;       // between a piece and the wall it stands against
  int tries = 30;               // placement attempts per piece
  double density = 1.0;         // multiplies every probability (capped at 1)
};

struct FurnishStats {
  int placed = 0;
  int failed = 0;  // pieces drawn that found no valid place
  std::map<std::string, int> failed_by_asset;
};

// Adds to layout.objects (keeping what is there, e.g. imported fixtures).
FurnishStats Furnish(Layout& layout, uint64_t seed, const FurniturePriors& priors = FurniturePriors::Default(),
                     const FurnishConfig& config = {});

}  // namespace zsn::scenes
