// Training pairs for the inpainter taken from the agent's own map: what the
// EAM handed the model at some step of an exploration (its input grid,
// agent/eam/inpainter_input.h: noisy room types, untyped cells, its walls)
// and the ground-truth plan rasterised on the same window. Written by
// `zsonbench train eam-pairs` (benchmark/harness/inpainter_pairs.h), read by
// `zsonbench train diffusion --eam-pairs`.
//
// File format (binary, little-endian): the line "zsonbench-inpainter-pairs 1\n",
// then per pair a name line (ending in '\n'), the grid size as one byte, then
// size * size bytes of the observation (classes or kUnknown) and size * size
// bytes of the plan.
#pragma once

#include <string>
#include <vector>

#include "agent/diffusion/plan_grid.h"

namespace zsn::agent::diffusion {

struct ObservedPlan {
  PlanGrid observed;  // classes where the agent knew them, kUnknown elsewhere
  PlanGrid plan;      // the truth on the same window
};

void WritePlanPairs(const std::string& path, const std::vector<ObservedPlan>& pairs);
// Throws FormatError naming the file on a bad header, a truncated pair or invalid classes.
std::vector<ObservedPlan> ReadPlanPairs(const std::string& path);

}  // namespace zsn::agent::diffusion
