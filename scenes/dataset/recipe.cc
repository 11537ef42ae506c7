#include "scenes/dataset/recipe.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "scenes/dataset/batch_import.h"
#include "scenes/layout/file_io.h"
#include "scenes/layout/layout_json.h"
#include "scenes/mesh/furniture_models.h"
#include "scenes/mesh/scene_file.h"
#include "core/error.h"
#include "core/log.h"

namespace zsn::scenes {
namespace {

namespace fs = std::filesystem;

void CheckKeys(const toml::table& t, const std::string& where, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : t) {
    (void)value;
    if (!allowed.count(std::string(key.str()))) {
      throw FormatError(where + ": unknown key '" + std::string(key.str()) + "'");
    }
  }
}

template <typename T>
void Get(const toml::table& t, const char* key, const std::string& where, T& out) {
  const toml::node* n = t.get(key);
  if (!n) return;
  if constexpr (std::is_same_v<T, std::string>) {
    if (!n->is_string()) throw FormatError(where + "." + key + ": expected a string");
    out = n->as_string()->get();
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!n->is_boolean()) throw FormatError(where + "." + key + ": expected true or false");
    out = n->as_boolean()->get();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!n->is_number()) throw FormatError(where + "." + key + ": expected a number");
    const double v = n->value<double>().value();
    if (!std::isfinite(v)) throw FormatError(where + "." + key + ": expected a finite number");
    out = static_cast<T>(v);
  } else {
    if (!n->is_integer()) throw FormatError(where + "." + key + ": expected an integer");
    const int64_t v = n->as_integer()->get();
    if (v < 0) throw FormatError(where + "." + key + ": expected a non-negative integer");
    if (static_cast<uint64_t>(v) > static_cast<uint64_t>(std::numeric_limits<T>::max())) {
      throw FormatError(where + "." + key + ": " + std::to_string(v) + " is too large (at most " +
                        std::to_string(std::numeric_limits<T>::max()) + ")");
    }
    out = static_cast<T>(v);
  }
}

std::string Hex(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

uint64_t Fnv1a64(const std::string& bytes, uint64_t hash) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

std::string PlanSplit(const std::string& relative_path) {
  return Fnv1a64(relative_path) % 10 >= 8 ? "val" : "train";
}

std::string DefaultCacheDir() {
  if (const char* env = std::getenv("ZSN_CACHE")) return env;
  return ".cache/zsonbench";
}

std::string DatasetFolder(const std::string& name_or_folder, const std::string& cache_dir) {
  if (fs::exists(fs::path(name_or_folder) / "dataset.json")) return name_or_folder;
  return (fs::path(cache_dir.empty() ? DefaultCacheDir() : cache_dir) / name_or_folder).string();
}

Recipe ReadRecipe(const std::string& path) { return ParseRecipe(ReadFile(path), path); }

Recipe ParseRecipe(const std::string& text, const std::string& path) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw FormatError(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  CheckKeys(root, path, {"dataset", "procgen", "furnish", "mesh"});
  Recipe r;
  const toml::table* d = root["dataset"].as_table();
  if (!d) throw FormatError(path + ": missing table [dataset]");
  const std::string w = path + ": dataset";
  CheckKeys(*d, w, {"name", "source", "seed", "count", "plans", "split", "limit"});
  Get(*d, "name", w, r.name);
  Get(*d, "source", w, r.source);
  Get(*d, "seed", w, r.seed);
  Get(*d, "count", w, r.count);
  Get(*d, "plans", w, r.plans);
  Get(*d, "split", w, r.split);
  Get(*d, "limit", w, r.limit);
  if (r.name.empty()) throw FormatError(w + ".name: required");
  api::CheckInsidePath(r.name, w + ".name");  // the cache's folder <name>
  if (r.name.find('/') != std::string::npos) throw FormatError(w + ".name: '" + r.name + "' holds a '/'; expected one name");
  if (r.source != "procgen" && r.source != "r2v" && r.source != "rplan" && r.source != "layouts") {
    throw FormatError(w + ".source: unknown source '" + r.source + "' (wanted procgen, r2v, rplan or layouts)");
  }
  if (r.source == "procgen" && r.count <= 0) throw FormatError(w + ".count: a procgen data set needs count > 0");
  if (r.source != "procgen" && r.plans.empty()) throw FormatError(w + ".plans: required for " + r.source);
  if (r.split != "train" && r.split != "val" && r.split != "all") {
    throw FormatError(w + ".split: expected train, val or all");
  }
  if (const toml::table* p = root["procgen"].as_table()) {
    const std::string pw = path + ": procgen";
    CheckKeys(*p, pw, {"min_rooms", "max_rooms", "min_area", "max_area", "room_scale"});
    Get(*p, "min_rooms", pw, r.procgen.min_rooms);
    Get(*p, "max_rooms", pw, r.procgen.max_rooms);
    Get(*p, "min_area", pw, r.procgen.min_area);
    Get(*p, "max_area", pw, r.procgen.max_area);
    Get(*p, "room_scale", pw, r.procgen.room_scale);
  }
  if (const toml::table* f = root["furnish"].as_table()) {
    const std::string fw = path + ": furnish";
    CheckKeys(*f, fw, {"density", "robot_radius"});
    Get(*f, "density", fw, r.furnish.density);
    Get(*f, "robot_radius", fw, r.furnish.robot_radius);
  }
  if (const toml::table* m = root["mesh"].as_table()) {
    const std::string mw = path + ": mesh";
    CheckKeys(*m, mw, {"triangle_budget", "models", "ceilings"});
    Get(*m, "triangle_budget", mw, r.triangle_budget);
    Get(*m, "models", mw, r.models);
    Get(*m, "ceilings", mw, r.ceilings);
  }
  return r;
}

BuildReport BuildDataset(const Recipe& r, const BuildOptions& options) {
  const std::string cache = options.cache_dir.empty() ? DefaultCacheDir() : options.cache_dir;
  BuildReport report;
  report.folder = (fs::path(cache) / r.name).string();
  fs::create_directories(report.folder);
  const int limit = options.limit > 0 ? options.limit : r.limit;
  auto log = Log("scenes");

  // The houses, before furnishing.
  std::vector<Layout> houses;
  if (r.source == "procgen") {
    const int n = limit > 0 ? std::min(limit, r.count) : r.count;
    for (int i = 0; i < n; ++i) {
      const uint64_t seed = r.seed + static_cast<uint64_t>(i);
      houses.push_back(GenerateHouse(seed, r.procgen, r.name + "-" + std::to_string(i)));
    }
  } else {
    // Relative to the data folder (--data); a folder of one's own layouts may be anywhere.
    const std::string root = fs::path(r.plans).is_absolute() ? r.plans : (fs::path(options.data_dir) / r.plans).string();
    std::vector<std::string> plans;
    for (const std::string& p : ListPlans(r.source, root)) {
      if (r.split == "all" || PlanSplit(p) == r.split) plans.push_back(p);
    }
    if (limit > 0 && static_cast<int>(plans.size()) > limit) plans.resize(limit);
    const ImportReport imported = ImportPlans(r.source, root, plans, options.check);
    report.skipped = imported.rejected() + imported.errors();
    houses = imported.layouts;
    WriteFileAtomic((fs::path(report.folder) / "import.csv").string(), imported.Csv());
  }

  std::shared_ptr<FurnitureCatalog> catalog = r.models ? FurnitureCatalog::Load() : nullptr;
  nlohmann::json index = nlohmann::json::array();
  std::string rejected_csv = "house,source_id,reason\n";
  uint64_t total = 14695981039346656037ULL;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < houses.size(); ++i) {
    Layout& l = houses[i];
    const uint64_t seed = r.seed * 1000003ULL + i;
    // Houses of one's own keep the furniture they hold; those without any are furnished.
    if (r.source != "layouts" || l.objects.empty()) Furnish(l, seed, FurniturePriors::Default(), r.furnish);
    if (catalog) AssignModels(l, *catalog, seed);
    HouseMeshOptions mo;
    mo.models = catalog.get();
    mo.triangle_budget = r.triangle_budget;
    mo.ceilings = r.ceilings;
    const HouseMesh mesh = BuildHouseMesh(l, mo);
    if (options.check) {
      const std::string why = options.check(l, mesh);
      if (!why.empty()) {
        log->warn("{}: left out: {}", l.name, why);
        rejected_csv += CsvField(l.name) + ',' + CsvField(l.source_id) + ',' + CsvField(why) + '\n';
        ++report.rejected;
        // A copy from an earlier build of this data set must not be loaded.
        for (const char* ext : {".glb", ".scene.json", ".layout.json"}) {
          fs::remove(fs::path(report.folder) / (l.name + ext));
        }
        continue;
      }
    }
    const std::string stem = (fs::path(report.folder) / l.name).string();
    WriteLayoutFile(stem + ".layout.json", l);
    ExportScene(stem, l, mesh);
    nlohmann::json entry = {{"name", l.name}, {"source_id", l.source_id}, {"rooms", l.rooms.size()},
                            {"objects", l.objects.size()}, {"triangles", mesh.triangles()}};
    for (const char* ext : {".glb", ".scene.json", ".layout.json"}) {
      const std::string bytes = ReadFile(stem + ext);
      const uint64_t h = Fnv1a64(bytes);
      total = Fnv1a64(Hex(h), total);
      entry[std::string("fnv1a64") + ext] = Hex(h);
    }
    index.push_back(entry);
    ++report.houses;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if ((i + 1) % 10 == 0 || i + 1 == houses.size()) {
      log->info("{}: {}/{} houses, {:.1f} houses/s, ETA {:.0f} s", r.name, i + 1, houses.size(), (i + 1) / secs,
                (houses.size() - i - 1) * secs / (i + 1));
    }
  }
  report.index_hash = Hex(total);
  WriteFileAtomic((fs::path(report.folder) / "rejected.csv").string(), rejected_csv);
  const nlohmann::json manifest = {{"dataset", r.name},  {"source", r.source}, {"seed", r.seed},
                                   {"houses", index},    {"skipped", report.skipped},
                                   {"rejected", report.rejected},
                                   {"fnv1a64", report.index_hash}};
  const fs::path manifest_path = fs::path(report.folder) / "dataset.json";
  std::string previous_hash;
  if (fs::exists(manifest_path)) {
    try {
      previous_hash = nlohmann::json::parse(ReadFile(manifest_path.string())).value("fnv1a64", "");
    } catch (const std::exception&) {
      previous_hash = "";
    }
  }
  WriteFileAtomic(manifest_path.string(), manifest.dump(1) + "\n");
  // Episode files name houses and hold geodesics of the houses they were made
  // from: when the houses changed, they are stale.
  if (!previous_hash.empty() && previous_hash != report.index_hash) {
    for (const auto& e : fs::directory_iterator(report.folder)) {
      const std::string f = e.path().filename().string();
      if (f.size() > 9 && f.compare(f.size() - 9, 9, ".jsonl.gz") == 0) report.stale_episodes.push_back(e.path().string());
    }
    std::sort(report.stale_episodes.begin(), report.stale_episodes.end());
  }
  return report;
}

std::string Fnv1a64Hex(const std::string& bytes) { return Hex(Fnv1a64(bytes)); }

}  // namespace zsn::scenes
