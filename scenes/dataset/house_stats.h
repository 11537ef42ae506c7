// Statistics of houses: per-house figures (rooms, area, rules, the longest
// start-to-object geodesic) and the report over many procedural houses that
// docs/procgen.md quotes (`zsonbench scenes report`).
#pragma once

#include <cstdint>
#include <string>

#include "scenes/layout/layout.h"

namespace zsn::scenes {

// The largest, over the HM3D target categories present and over the navigable
// cells of the main part, of the geodesic distance to the nearest instance of
// the category (from the cells within 1 m of its footprint): the d0 of the
// longest ObjectNav episode the house allows. 0 when no target is present.
double LongestObjectGeodesic(const Layout& layout, double robot_radius = 0.18);

struct ProcgenReportArgs {
  int count = 1000;
  uint64_t seed = 0;
  std::string csv;  // per-house rows, if set
};

std::string ProcgenReport(const ProcgenReportArgs& args);

}  // namespace zsn::scenes
