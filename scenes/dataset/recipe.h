// Dataset recipes (`scenes/recipes/*.toml`): what a named house data set is made
// of and how, so that `zsonbench scenes build RECIPE` makes the same files from
// the same recipe on any machine. Unknown keys are errors naming the file and key.
//
//   [dataset]  name, source = "procgen" | "r2v" | "rplan" | "layouts", seed, count (procgen),
//              plans (r2v/rplan: folder under the data folder; layouts: a folder
//              of .layout.json files, under the data folder or absolute), split ("train",
//              "val", "all"), limit (0 = all)
//   [procgen]  min_rooms, max_rooms, min_area, max_area
//   [furnish]  density, robot_radius
//   [mesh]     triangle_budget, models (Sweet Home 3D models, or boxes), ceilings
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenes/dataset/batch_import.h"
#include "scenes/furnish/furnisher.h"
#include "scenes/procgen/house_generator.h"

namespace zsn::scenes {

struct Recipe {
  std::string name;
  std::string source = "procgen";
  uint64_t seed = 0;
  int count = 0;
  std::string plans;           // relative to the data folder, or absolute
  std::string split = "all";   // r2v / rplan: train, val or all
  int limit = 0;
  HouseGeneratorConfig procgen;
  FurnishConfig furnish;
  size_t triangle_budget = 60000;
  bool models = true;
  bool ceilings = true;
};

Recipe ReadRecipe(const std::string& path);
// The same from a file's text (`path` names it in errors).
Recipe ParseRecipe(const std::string& text, const std::string& path);

// The fixed split of real plans: FNV-1a 64 of the plan's relative path; the
// last decimal digit 8 or 9 is val (20%), the rest train.
std::string PlanSplit(const std::string& relative_path);

struct BuildOptions {
  std::string data_dir = "../shared/data";
  std::string cache_dir;  // default: $ZSN_CACHE, else .cache/zsonbench
  int limit = 0;          // overrides the recipe's limit when > 0
  // Run on every imported plan's bare structure and on every built house as
  // furnished; a house that fails is left out with its reason (import.csv for
  // a plan, rejected.csv for a built house). `scenes build` passes the
  // geometric reachability check of sim/nav.
  HouseCheck check;
};

struct BuildReport {
  std::string folder;      // where the files went
  int houses = 0;
  int skipped = 0;         // plans rejected by their importer (or the check on import)
  int rejected = 0;        // built houses the check rejected (rejected.csv)
  std::string index_hash;  // FNV-1a 64 over every file written, in order (hex)
  // Episode files (*.jsonl.gz) in the folder made from houses that have now
  // changed (the content hash differs from the previous build's): remake them.
  std::vector<std::string> stale_episodes;
};

// Makes every house of the recipe: generate or import, furnish, choose models,
// build meshes, check them (options.check), export `<name>.glb` +
// `<name>.scene.json` + `<name>.layout.json`, and write `dataset.json` (the
// recipe, the houses, each file's hash) and `rejected.csv` (house, source_id,
// reason of each built house the check left out, whose files from an earlier
// build are removed).
BuildReport BuildDataset(const Recipe& recipe, const BuildOptions& options);

std::string DefaultCacheDir();
// The folder of a data set: `name_or_folder` itself when it holds a
// dataset.json, else <cache_dir or DefaultCacheDir()>/<name>.
std::string DatasetFolder(const std::string& name_or_folder, const std::string& cache_dir = "");
uint64_t Fnv1a64(const std::string& bytes, uint64_t hash = 14695981039346656037ULL);
// Fnv1a64 of `bytes` as 16 hex digits, as dataset.json writes hashes.
std::string Fnv1a64Hex(const std::string& bytes);

}  // namespace zsn::scenes
