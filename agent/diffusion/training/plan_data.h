// Plan sets for training and evaluation, rasterised to PlanGrids: real R2V plans
// of a split (through the R2V importer), procedural houses of a recipe, or any
// folder of plans the importers read (zsonbench *.layout.json, R2V *.txt,
// RPLAN *.json).
#pragma once

#include <string>
#include <vector>

#include "agent/diffusion/training/rasterize.h"
#include "scenes/layout/layout.h"

namespace zsn::agent::diffusion {

struct PlanSet {
  std::string source;
  std::vector<PlanGrid> grids;
  int plans = 0;     // plans read
  int rejected = 0;  // plans the importer rejected or without floor
  int cropped = 0;   // houses larger than the grid, cut to the window around their centre
};

// One grid per house, centred on its bounds.
PlanSet RasterizeAll(const std::string& source, const std::vector<scenes::Layout>& layouts,
                     const RasterizeOptions& options = {});
// For training: the centred grid and, for a house longer than the grid, windows
// at both ends of its long axis, so every part of a big house is seen.
std::vector<PlanGrid> TrainingWindows(const scenes::Layout& layout, const RasterizeOptions& options = {});

// R2V plans of `split` ("train", "val" or "all") under `plans_dir`.
std::vector<scenes::Layout> ReadR2vSplit(const std::string& plans_dir, const std::string& split);
// The first `limit` houses (0 = all) of a procgen recipe, generated.
std::vector<scenes::Layout> GenerateRecipe(const std::string& recipe_path, int limit);
// Every plan in a folder: *.layout.json if there are any, else R2V *.txt, else RPLAN *.json.
std::vector<scenes::Layout> ReadPlanFolder(const std::string& dir, std::string* source = nullptr);

}  // namespace zsn::agent::diffusion
