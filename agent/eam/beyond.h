// What lies beyond each frontier: the unknown region a frontier opens onto,
// and what the EAM believes of it. MHR's environment level scores a frontier
// by this region (issue 32), not by the seen cells around it: those are on
// the side already looked at, where the target is by construction not.
//
// The unknown cells of the EAM's grid (unknown on the occupancy map as last
// read, not seen) are shared out among the frontiers by a multi-source
// shortest-path search from every frontier's cells through unknown cells
// only (8-connected, no diagonal step between two obstacle cells, at most
// `depth` m in), each cell going to the frontier
// nearest it. A cell then counts by what the map believes of it
// (EnvironmentalAttributesMap::UnseenBelief): its believed floor times its
// room vector, in m^2 of each room type; a cell believed to lie outside
// every room (floor 0) counts nothing; a cell with no belief counts as
// unknown area, except within `context_depth` m of its frontier, where it
// is taken to continue the room around the frontier (FrontierRooms: the
// cells within 1 m of it, seen or predicted), when that is known. The
// occupancy state is the EAM's last read, kept within 2 cells of the seen
// part: a wall seen farther out is not there to close a region.
#pragma once

#include <vector>

#include "agent/eam/eam.h"
#include "agent/mapping/frontiers.h"
#include "agent/mapping/occupancy_map.h"

namespace zsn::agent::eam {

struct BeyondConfig {
  double depth = 6.0;          // m into the unknown from the frontier's cells
  double context_depth = 1.0;  // m: unbelieved cells this near continue the frontier's seen room (0: none)
};

struct Beyond {
  RoomVector area{};     // m^2 of each room type expected behind the frontier (context included)
  double unknown = 0.0;  // m^2 of cells with no belief (not counted in `area`)
  double outside = 0.0;  // m^2 believed to lie outside every room ((1 - floor) of believed cells)
  double context = 0.0;  // m^2 of `area` that is the seen room continued
};

// One Beyond per frontier, in order. `frame` is the map the frontiers were
// found on (their cells are its cells).
std::vector<Beyond> RegionsBeyond(const EnvironmentalAttributesMap& eam, const std::vector<Frontier>& frontiers,
                                  const MapFrame& frame, const BeyondConfig& config = {});

}  // namespace zsn::agent::eam
