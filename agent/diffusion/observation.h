// Observation masks shaped like a robot's exploration: the cells a robot sees
// while it walks through the plan, so evaluation hides what a real agent would
// not have seen yet (whole unvisited rooms, the far side of walls).
#pragma once

#include <cstdint>
#include <vector>

#include "agent/diffusion/plan_grid.h"

namespace zsn::agent::diffusion {

struct ExploreOptions {
  double view_radius = 3.0;  // metres a robot sees around itself
  int look_every = 2;        // cells walked between looks
};

struct Observation {
  PlanGrid known;              // the plan with unobserved cells kUnknown
  std::vector<uint8_t> mask;   // 1 where observed
  double fraction = 0.0;       // observed house cells / house cells
};

// A robot starts on a random floor cell and walks shortest paths (through floor
// and doors) to random floor cells, looking around every `look_every` cells:
// it observes the cells within view_radius whose line of sight from it crosses
// no wall (the wall cell itself is seen), until at least `fraction` of the house
// cells are observed or nothing reachable is left. Seeded; the same arguments
// give the same mask. A plan without floor cells throws Error.
Observation Explore(const PlanGrid& truth, double fraction, uint64_t seed, const ExploreOptions& options = {});

// The cells visible from (row, col) within `radius_cells`, marked 1 in `mask`.
void Look(const PlanGrid& truth, int row, int col, double radius_cells, std::vector<uint8_t>& mask);

// Applies a mask: cells with mask 0 become kUnknown.
PlanGrid Hide(const PlanGrid& truth, const std::vector<uint8_t>& mask);

}  // namespace zsn::agent::diffusion
