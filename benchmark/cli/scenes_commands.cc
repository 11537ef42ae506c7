#include "benchmark/cli/scenes_commands.h"

#include <filesystem>
#include <cstdio>
#include <iostream>
#include <memory>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenes/dataset/batch_import.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "scenes/mesh/furniture_models.h"
#include "scenes/mesh/scene_file.h"
#include "scenes/procgen/house_generator.h"
#include "scenes/furnish/furnisher.h"
#include "scenes/dataset/house_stats.h"
#include "scenes/layout/layout_json.h"
#include "scenes/topdown/topdown.h"
#include "core/error.h"
#include "core/shipped.h"
#include "sim/nav/reachability.h"

namespace zsn::cli {
namespace fs = std::filesystem;

namespace {

struct ImportArgs {
  std::string source;
  std::string root;
  std::string out;
  std::string report;
  int limit = 0;
  int pictures = 0;
  bool check = true;
};

struct GenerateArgs {
  uint64_t seed = 0;
  int count = 4;
  std::string out = "results/houses";
  int pictures = 4;
  bool furnish = true;
  scenes::HouseGeneratorConfig config;
};

void RunGenerate(const GenerateArgs& a) {
  for (int i = 0; i < a.count; ++i) {
    const uint64_t seed = a.seed + static_cast<uint64_t>(i);
    scenes::Layout l = scenes::GenerateHouse(seed, a.config, "procgen-" + std::to_string(seed));
    if (a.furnish) scenes::Furnish(l, seed ^ 0x9e3779b97f4a7c15ULL);
    scenes::WriteLayoutFile((fs::path(a.out) / (l.name + ".layout.json")).string(), l);
    if (i < a.pictures) scenes::WriteTopDown((fs::path(a.out) / (l.name + ".png")).string(), l);
    std::cout << l.name << ": " << l.rooms.size() << " rooms, " << scenes::FloorArea(l) << " m2\n";
  }
}

struct ShowArgs {
  std::string file;
  std::string out;
  double ppm = 40.0;
};

// What `scenes import` and `scenes build` check every house with.
scenes::HouseCheck GeometricCheck() {
  return [](const scenes::Layout& layout, const scenes::HouseMesh& mesh) { return sim::ReachProblem(layout, mesh); };
}

void RunImport(const ImportArgs& a) {
  std::vector<std::string> plans = scenes::ListPlans(a.source, a.root);
  if (a.limit > 0 && static_cast<int>(plans.size()) > a.limit) plans.resize(a.limit);
  const scenes::ImportReport report = scenes::ImportPlans(a.source, a.root, plans, a.check ? GeometricCheck() : scenes::HouseCheck());
  std::cout << report.Summary();
  if (!a.report.empty()) {
    scenes::WriteFileAtomic(a.report, report.Csv());
    std::cout << "report: " << a.report << "\n";
  }
  if (!a.out.empty()) {
    for (size_t i = 0; i < report.layouts.size(); ++i) {
      const scenes::Layout& l = report.layouts[i];
      scenes::WriteLayoutFile((fs::path(a.out) / (l.name + ".layout.json")).string(), l);
      if (static_cast<int>(i) < a.pictures) scenes::WriteTopDown((fs::path(a.out) / (l.name + ".png")).string(), l);
    }
    std::cout << "layouts: " << a.out << "\n";
  }
}

scenes::Layout ReadAnyLayout(const std::string& file) {
  const std::string suffix = ".scene.json";
  if (file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return scenes::LoadScene(file).layout;
  }
  return scenes::ReadLayoutFile(file);
}

struct ExportArgs {
  std::string layout;
  std::string out;
  size_t budget = 60000;
  uint64_t seed = 0;
  bool boxes = false;
};

void RunExport(const ExportArgs& a) {
  scenes::Layout l = ReadAnyLayout(a.layout);
  auto catalog = a.boxes ? nullptr : scenes::FurnitureCatalog::Load();
  if (catalog) scenes::AssignModels(l, *catalog, a.seed);
  scenes::HouseMeshOptions options;
  options.models = catalog.get();
  options.triangle_budget = a.budget;
  const scenes::HouseMesh mesh = scenes::BuildHouseMesh(l, options);
  std::string stem = a.out;
  if (stem.empty()) {
    stem = a.layout.substr(0, a.layout.find(".layout.json"));
  }
  const std::string sidecar = scenes::ExportScene(stem, l, mesh);
  size_t modelled = 0;
  for (const auto& o : l.objects) modelled += o.mesh.rfind("sh3f:", 0) == 0;
  std::cout << sidecar << ": " << mesh.parts.size() << " nodes, " << mesh.triangles() << " triangles, " << modelled
            << " of " << l.objects.size() << " pieces with Sweet Home 3D models\n";
}

void RunShow(const ShowArgs& a) {
  const scenes::Layout layout = ReadAnyLayout(a.file);
  std::string out = a.out;
  if (out.empty()) {
    fs::path p(a.file);
    std::string stem = p.filename().string();
    stem = stem.substr(0, stem.find('.'));
    out = (p.parent_path() / (stem + ".png")).string();
  }
  scenes::TopDownOptions options;
  options.pixels_per_metre = a.ppm;
  scenes::WriteTopDown(out, layout, options);
  std::cout << out << "\n";
}

// Each file's summary and the geometric reachability check (sim/nav) as
// `scenes import` / `scenes build` apply it, with totals; exits non-zero when
// a house fails.
void RunCheck(const std::vector<std::string>& files, bool bare, const std::string& pictures) {
  int failed = 0, rooms = 0, cut_off = 0, narrow = 0;
  std::shared_ptr<scenes::FurnitureCatalog> catalog;
  for (const std::string& file : files) {
    scenes::Layout layout = ReadAnyLayout(file);
    if (bare) layout.objects.clear();
    scenes::HouseMeshOptions options;
    options.ceilings = false;
    // Pieces with Sweet Home 3D models (scene files) are drawn as built.
    for (const scenes::ObjectInstance& o : layout.objects) {
      if (o.mesh.rfind("sh3f:", 0) != 0) continue;
      if (!catalog) catalog = scenes::FurnitureCatalog::Load();
      options.models = catalog.get();
      break;
    }
    const scenes::HouseMesh mesh = scenes::BuildHouseMesh(layout, options);
    scenes::Layout no_objects = layout;
    no_objects.objects.clear();  // view points are not needed
    const sim::NavGrid grid = sim::NavGrid::Build(no_objects, mesh);
    const sim::HouseReach reach = sim::CheckReach(layout, grid);
    // The verdict `scenes import` and `scenes build` would give.
    const std::string why = sim::ReachProblem(layout, mesh);
    if (!pictures.empty() && !why.empty()) {
      fs::create_directories(pictures);
      const std::string png = (fs::path(pictures) / (layout.name + "_reach.png")).string();
      cv::Mat picture;
      cv::resize(sim::DrawReach(grid, reach), picture, cv::Size(), 4, 4, cv::INTER_NEAREST);
      if (!cv::imwrite(png, picture)) throw IoError(png + ": cannot write the picture");
    }
    rooms += static_cast<int>(layout.rooms.size());
    cut_off += static_cast<int>(reach.CutOff().size());
    narrow += static_cast<int>(reach.NoNavigableFloor().size());
    failed += !why.empty();
    std::cout << layout.name << ": " << layout.rooms.size() << " rooms, " << layout.doors.size() << " doors, "
              << layout.objects.size() << " objects, " << scenes::FloorArea(layout) << " m2: "
              << (why.empty() ? "passes" : why) << "\n";
  }
  if (files.size() > 1) {
    std::cout << files.size() << " houses, " << failed << " fail the check; " << rooms << " rooms, " << cut_off
              << " with navigable floor cut off, " << narrow << " without navigable floor"
              << (bare ? "" : " (furniture included)") << "\n";
  }
  if (failed) throw Error(std::to_string(failed) + " of " + std::to_string(files.size()) + " houses failed the check");
}

}  // namespace

void RunQuickstart(const std::string& out, int count, const ViewWriter& view) {
  std::cout << "zsonbench quickstart: " << count << " furnished procedural houses as scene files in " << out << "\n\n";
  const auto catalog = scenes::FurnitureCatalog::Load();
  std::printf("%-12s %5s %8s %7s %9s %9s %12s\n", "house", "rooms", "area_m2", "objects", "triangles", "rules_ok",
              "longest_d0_m");
  for (int i = 0; i < count; ++i) {
    const uint64_t seed = 1000 + static_cast<uint64_t>(i);
    scenes::Layout l = scenes::GenerateHouse(seed, {}, "procgen-" + std::to_string(seed));
    scenes::Furnish(l, seed ^ 0x9e3779b97f4a7c15ULL);
    scenes::AssignModels(l, *catalog, seed);
    const scenes::HouseRules r = scenes::CheckHouseRules(l);
    const bool ok = r.kitchen_next_to_dining && r.bathroom_from_each_bedroom && r.hallways_join_zones &&
                    r.one_exterior_door && r.every_room_reachable;
    scenes::HouseMeshOptions options;
    options.models = catalog.get();
    const scenes::HouseMesh mesh = scenes::BuildHouseMesh(l, options);
    const std::string stem = (fs::path(out) / l.name).string();
    scenes::WriteLayoutFile(stem + ".layout.json", l);
    const std::string sidecar = scenes::ExportScene(stem, l, mesh);
    scenes::WriteTopDown(stem + ".png", l);
    if (view) view(sidecar, stem + "_view.png");
    std::printf("%-12s %5zu %8.1f %7zu %9zu %9s %12.1f\n", l.name.c_str(), l.rooms.size(), scenes::FloorArea(l),
                l.objects.size(), mesh.triangles(), ok ? "yes" : "no", scenes::LongestObjectGeodesic(l));
  }
  std::cout << "\nscene files: " << out << "/procgen-*.glb + .scene.json; top-down pictures: " << out
            << "/procgen-*.png; first-person views (640x480, from the middle of the largest room): " << out
            << "/procgen-*_view.png\n";
}

void AddScenesCommands(CLI::App& app, const ViewWriter& view) {
  auto qs_out = std::make_shared<std::string>("results/quickstart");
  auto qs_count = std::make_shared<int>(4);
  auto* qs = app.add_subcommand("quickstart", "the README's main job: make a few furnished houses and draw them");
  qs->add_option("--out", *qs_out, "output folder")->capture_default_str();
  qs->add_option("--count", *qs_count, "houses")->capture_default_str();
  qs->callback([qs_out, qs_count, view] { RunQuickstart(*qs_out, *qs_count, view); });

  CLI::App* scenes = app.add_subcommand("scenes", "make, import, check and draw houses");
  scenes->require_subcommand(1);

  auto check_paths = std::make_shared<std::vector<std::string>>();
  auto check_bare = std::make_shared<bool>(false);
  auto check_pictures = std::make_shared<std::string>();
  auto* check = scenes->add_subcommand(
      "check", "read layout or scene files strictly and check that the robot can reach every room from the front door");
  check->add_option("FILE", *check_paths, ".layout.json or .scene.json files")->required();
  check->add_flag("--no-furniture", *check_bare, "check the walls and doors only");
  check->add_option("--pictures", *check_pictures, "draw each failing house's navigable cells here (<name>_reach.png)");
  check->callback([check_paths, check_bare, check_pictures] { RunCheck(*check_paths, *check_bare, *check_pictures); });

  auto imp = std::make_shared<ImportArgs>();
  auto* import = scenes->add_subcommand("import", "import real floor plans (r2v, rplan) with a per-plan report");
  import->add_option("SOURCE", imp->source, "r2v or rplan")->required()->check(CLI::IsMember({"r2v", "rplan"}));
  import->add_option("DIR", imp->root, "folder of plans (e.g. ../shared/data/r2v-floorplans/plans)")->required();
  import->add_option("--out", imp->out, "write each imported house as <name>.layout.json here");
  import->add_option("--report", imp->report, "write the plan,status,reason CSV here");
  import->add_option("--limit", imp->limit, "import only the first N plans (sorted by path)");
  import->add_option("--pictures", imp->pictures, "also draw the first N imported houses as PNG");
  import->add_flag("!--no-check", imp->check,
                   "keep houses the geometric check (every room reachable from the front door in the built mesh) rejects");
  import->callback([imp] { RunImport(*imp); });

  auto gen = std::make_shared<GenerateArgs>();
  auto* g = scenes->add_subcommand("generate", "generate procedural houses (unfurnished layouts)");
  g->add_option("--seed", gen->seed, "seed of the first house; house i uses seed + i")->capture_default_str();
  g->add_option("--count", gen->count, "number of houses")->capture_default_str();
  g->add_option("--out", gen->out, "output folder")->capture_default_str();
  g->add_option("--pictures", gen->pictures, "draw the first N as PNG")->capture_default_str();
  g->add_option("--min-rooms", gen->config.min_rooms)->capture_default_str();
  g->add_option("--max-rooms", gen->config.max_rooms)->capture_default_str();
  g->add_flag("!--no-furniture", gen->furnish, "leave the houses unfurnished");
  g->callback([gen] { RunGenerate(*gen); });

  auto priors_data = std::make_shared<std::string>("../shared/data");
  auto priors_out = std::make_shared<std::string>("scenes/furnish/priors.json");
  auto* pr = scenes->add_subcommand("priors", "compute the furniture priors from ProcTHOR and MP3D (train) annotations");
  pr->add_option("--data", *priors_data, "the shared data folder")->capture_default_str();
  pr->add_option("--out", *priors_out, "where to write the priors")->capture_default_str();
  pr->callback([priors_data, priors_out] {
    const scenes::FurniturePriors p = scenes::ComputePriors(*priors_data);
    scenes::WriteFileAtomic(*priors_out, p.ToJson());
    size_t n = 0;
    for (const auto& [room, list] : p.rooms) n += list.size();
    std::cout << *priors_out << ": " << n << " (room type, piece) priors over " << p.rooms.size() << " room types\n";
  });

  auto rep = std::make_shared<scenes::ProcgenReportArgs>();
  auto* r = scenes->add_subcommand("report", "generate and furnish N procedural houses and report their statistics");
  r->add_option("--count", rep->count, "houses")->capture_default_str();
  r->add_option("--seed", rep->seed, "first seed")->capture_default_str();
  r->add_option("--csv", rep->csv, "per-house CSV");
  r->callback([rep] { std::cout << scenes::ProcgenReport(*rep); });

  auto recipe = std::make_shared<std::string>();
  auto bopt = std::make_shared<scenes::BuildOptions>();
  auto* b = scenes->add_subcommand("build", "make a named data set of scene files from a recipe (scenes/recipes/*.toml)");
  b->add_option("RECIPE", *recipe, "a recipe file, or a name in scenes/recipes (procgen-train, r2v-val, ...)")->required();
  b->add_option("--data", bopt->data_dir, "the shared data folder (real plans)")->capture_default_str();
  b->add_option("--cache", bopt->cache_dir, "output root (default $ZSN_CACHE or .cache/zsonbench)");
  b->add_option("--limit", bopt->limit, "make only the first N houses");
  b->callback([recipe, bopt] {
    std::string path = *recipe;
    if (!fs::exists(path)) path = api::ShippedPath("scenes/recipes/" + *recipe + ".toml");
    if (!fs::exists(path)) throw Error(*recipe + ": no such recipe file or name in scenes/recipes");
    scenes::BuildOptions options = *bopt;
    options.check = GeometricCheck();
    const scenes::BuildReport r = scenes::BuildDataset(scenes::ReadRecipe(path), options);
    std::cout << r.folder << ": " << r.houses << " houses";
    if (r.skipped) std::cout << " (" << r.skipped << " plans rejected, see import.csv)";
    if (r.rejected) std::cout << " (" << r.rejected << " built houses left out by the reachability check, see rejected.csv)";
    for (const std::string& f : r.stale_episodes) {
      std::cout << "\nwarning: " << f << " was made from the houses before this build; remake it with zsonbench episodes make";
    }
    std::cout << ", content hash " << r.index_hash << "\n";
  });

  auto ex = std::make_shared<ExportArgs>();
  auto* e = scenes->add_subcommand("export", "write a layout as a scene file: .glb mesh + .scene.json sidecar");
  e->add_option("LAYOUT", ex->layout, "a .layout.json file")->required();
  e->add_option("--out", ex->out, "output stem (default: beside LAYOUT)");
  e->add_option("--budget", ex->budget, "triangles for the whole house")->capture_default_str();
  e->add_option("--seed", ex->seed, "seed for choosing furniture models")->capture_default_str();
  e->add_flag("--boxes", ex->boxes, "draw every piece as a box of its size (no Sweet Home 3D models)");
  e->callback([ex] { RunExport(*ex); });

  auto show = std::make_shared<ShowArgs>();
  auto* sh = scenes->add_subcommand("show", "write a top-down PNG of a house");
  sh->add_option("FILE", show->file, "a .layout.json or .scene.json file")->required();
  sh->add_option("--out", show->out, "PNG path (default: beside FILE)");
  sh->add_option("--ppm", show->ppm, "pixels per metre")->capture_default_str();
  sh->callback([show] { RunShow(*show); });
}

}  // namespace zsn::cli
