#include "agent/diffusion/training/plan_data.h"

#include <algorithm>
#include <filesystem>

#include "scenes/dataset/batch_import.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/layout_json.h"
#include "scenes/procgen/house_generator.h"
#include "core/error.h"

namespace zsn::agent::diffusion {
namespace fs = std::filesystem;

namespace {

bool HasFloor(const PlanGrid& g) {
  return std::any_of(g.cells.begin(), g.cells.end(), [](uint8_t c) { return IsRoom(c); });
}

}  // namespace

PlanSet RasterizeAll(const std::string& source, const std::vector<scenes::Layout>& layouts,
                     const RasterizeOptions& options) {
  PlanSet set;
  set.source = source;
  const double side = options.size * options.cell;
  for (const scenes::Layout& l : layouts) {
    ++set.plans;
    PlanGrid g = Rasterize(l, options);
    if (!HasFloor(g)) {
      ++set.rejected;
      continue;
    }
    const auto [lo, hi] = scenes::Bounds(l);
    if (std::max(hi.x() - lo.x(), hi.y() - lo.y()) > side) ++set.cropped;
    set.grids.push_back(std::move(g));
  }
  return set;
}

std::vector<PlanGrid> TrainingWindows(const scenes::Layout& layout, const RasterizeOptions& options) {
  std::vector<PlanGrid> out;
  out.push_back(Rasterize(layout, options));
  const auto [lo, hi] = scenes::Bounds(layout);
  const double side = options.size * options.cell;
  const scenes::Vec2 extent = hi - lo;
  const int axis = extent.x() >= extent.y() ? 0 : 1;
  if (extent[axis] > side) {
    for (const double end : {lo[axis] + 0.5 * side, hi[axis] - 0.5 * side}) {
      RasterizeOptions o = options;
      o.center = 0.5 * (lo + hi);
      o.center[axis] = end;
      out.push_back(Rasterize(layout, o));
    }
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const PlanGrid& g) { return !HasFloor(g); }), out.end());
  return out;
}

std::vector<scenes::Layout> ReadR2vSplit(const std::string& plans_dir, const std::string& split) {
  if (split != "train" && split != "val" && split != "all") throw Error("R2V split must be train, val or all: " + split);
  if (!fs::is_directory(plans_dir)) throw IoError(plans_dir + ": no such folder of R2V plans");
  std::vector<std::string> chosen;
  for (const std::string& rel : scenes::ListPlans("r2v", plans_dir)) {
    if (split == "all" || scenes::PlanSplit(rel) == split) chosen.push_back(rel);
  }
  return scenes::ImportPlans("r2v", plans_dir, chosen).layouts;
}

std::vector<scenes::Layout> GenerateRecipe(const std::string& recipe_path, int limit) {
  const scenes::Recipe r = scenes::ReadRecipe(recipe_path);
  if (r.source != "procgen") throw Error(recipe_path + ": not a procgen recipe (source " + r.source + ")");
  const int n = limit > 0 ? std::min(limit, r.count) : r.count;
  std::vector<scenes::Layout> out;
  for (int i = 0; i < n; ++i) out.push_back(scenes::GenerateHouse(r.seed + static_cast<uint64_t>(i), r.procgen));
  return out;
}

std::vector<scenes::Layout> ReadPlanFolder(const std::string& dir, std::string* source) {
  if (!fs::is_directory(dir)) throw IoError(dir + ": no such folder of plans");
  std::vector<std::string> layouts;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 12 && name.compare(name.size() - 12, 12, ".layout.json") == 0) layouts.push_back(e.path().string());
  }
  std::sort(layouts.begin(), layouts.end());
  std::vector<scenes::Layout> out;
  if (!layouts.empty()) {
    if (source) *source = "layout";
    for (const std::string& p : layouts) out.push_back(scenes::ReadLayoutFile(p));
    return out;
  }
  for (const std::string src : {"r2v", "rplan"}) {
    const std::vector<std::string> plans = scenes::ListPlans(src, dir);
    if (plans.empty()) continue;
    if (source) *source = src;
    return scenes::ImportPlans(src, dir, plans).layouts;
  }
  throw Error(dir + ": no plans (*.layout.json, R2V *.txt or RPLAN *.json)");
}

}  // namespace zsn::agent::diffusion
