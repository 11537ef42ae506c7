#include "benchmark/harness/runner.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "benchmark/harness/progress.h"
#include "benchmark/harness/results.h"
#include "benchmark/harness/row_settings.h"
#include "benchmark/harness/run_episode.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "sim/api/error.h"
#include "sim/env/episode.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

struct Item {
  size_t config;
  size_t episode;
};

// One line, rewritten in place on a terminal; a line per 5% otherwise (logs).

}  // namespace

std::pair<int, int> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used = 0;
    k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    n = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw Error("--shard " + text + ": expected K/N, such as 2/4");
  }
  if (n < 1 || k < 1 || k > n) throw Error("--shard " + text + ": K must be between 1 and N");
  return {k, n};
}

std::optional<std::pair<int, int>> ShardFromSlurm(const std::function<const char*(const char*)>& env) {
  const char* count = env("SLURM_ARRAY_TASK_COUNT");
  if (!count || !*count) return std::nullopt;
  const char* id = env("SLURM_ARRAY_TASK_ID");
  const char* min = env("SLURM_ARRAY_TASK_MIN");
  auto number = [](const char* name, const char* text) {
    try {
      size_t used = 0;
      const int v = std::stoi(text ? text : "", &used);
      if (used != std::string(text).size()) throw std::invalid_argument("trailing");
      return v;
    } catch (const std::exception&) {
      throw Error(std::string(name) + "=" + (text ? text : "(unset)") + ": expected a whole number (a Slurm job array task)");
    }
  };
  const int n = number("SLURM_ARRAY_TASK_COUNT", count);
  const int k = number("SLURM_ARRAY_TASK_ID", id) - (min && *min ? number("SLURM_ARRAY_TASK_MIN", min) : 0) + 1;
  if (n < 1 || k < 1 || k > n) {
    throw Error("SLURM_ARRAY_TASK_ID " + std::string(id) + " of " + std::to_string(n) +
                " tasks: the array must be contiguous (--array=0-" + std::to_string(n - 1) + " or 1-" +
                std::to_string(n) + ")");
  }
  return std::make_pair(k, n);
}

RunReport RunSuite(const Suite& suite, const RunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count) {
    throw Error("shard " + std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count) +
                ": K must be between 1 and N");
  }
  const std::string cache = options.cache_dir.empty() ? scenes::DefaultCacheDir() : options.cache_dir;
  const std::string folder = scenes::DatasetFolder(suite.dataset, cache);
  if (!fs::exists(fs::path(folder) / "dataset.json")) {
    throw Error(suite.path + ": suite.dataset: no data set '" + suite.dataset + "' (looked in " + folder +
                "); make it with zsonbench scenes build " + suite.dataset);
  }
  const std::string episodes_path = (fs::path(folder) / suite.episodes).string();
  if (!fs::exists(episodes_path)) {
    throw Error(suite.path + ": suite.episodes: " + episodes_path + " does not exist; make it with zsonbench episodes make " +
                suite.dataset);
  }
  std::vector<sim::Episode> episodes = sim::ReadEpisodes(episodes_path);
  if (suite.limit > 0 && static_cast<int>(episodes.size()) > suite.limit) episodes.resize(suite.limit);
  std::vector<std::string> ids;
  for (const sim::Episode& e : episodes) ids.push_back(e.id);

  const bool sharded = options.shard_count > 1;
  const std::string shard_text = std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count);
  RunReport report;
  report.out_dir = options.out_dir;
  if (report.out_dir.empty()) {
    fs::path p = fs::path("results") / suite.name;
    if (sharded) p /= "shard-" + std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count);
    report.out_dir = p.string();
  }
  fs::create_directories(report.out_dir);

  // Resume: rows already done, if made under the settings of now.
  ResultSet done;
  ReadPartials(report.out_dir, done);
  std::string dataset_hash;
  try {
    dataset_hash = nlohmann::json::parse(scenes::ReadFile((fs::path(folder) / "dataset.json").string()))
                       .value("fnv1a64", std::string());
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(folder + "/dataset.json: " + e.what());
  }
  const std::string episodes_hash = scenes::Fnv1a64Hex(scenes::ReadFile(episodes_path));
  std::map<std::string, nlohmann::json> recorded = ReadRecordedSettings(report.out_dir);
  std::map<std::string, nlohmann::json> now;
  std::string changed;
  std::set<std::string> stale;
  for (const SuiteConfig& c : suite.configs) {
    now[c.name] = RowSettings(suite, c, dataset_hash, episodes_hash);
    int rows = 0;
    for (const auto& [key, row] : done.rows) rows += key.first == c.name;
    if (rows == 0) continue;
    auto it = recorded.find(c.name);
    std::vector<std::string> what;
    if (it == recorded.end()) {
      what.push_back("its settings were not recorded (a run from before " + std::string(kSettingsFile) + ")");
    } else {
      what = SettingsChanges(it->second, now[c.name]);
    }
    if (what.empty()) continue;
    stale.insert(c.name);
    changed += "\n  configuration '" + c.name + "' (" + std::to_string(rows) + " rows):";
    for (const std::string& w : what) changed += "\n    " + w;
  }
  if (!stale.empty()) {
    if (!options.force) {
      throw Error(report.out_dir + ": rows there were made under other settings than " + suite.path + " has now:" +
                  changed + "\nrun again with --force to drop those rows and run them again, or into another folder (--out)");
    }
    for (ResultSet::Lines* lines : {&done.rows, &done.timing, &done.trajectories}) {
      for (auto it = lines->begin(); it != lines->end();) {
        if (stale.count(it->first.first)) {
          report.dropped += lines == &done.rows;
          it = lines->erase(it);
        } else {
          ++it;
        }
      }
    }
    WritePartials(report.out_dir, done);
  }
  for (const auto& [name, s] : now) recorded[name] = s;
  WriteRecordedSettings(report.out_dir, recorded);
  std::vector<Item> todo;
  size_t index = 0;
  for (size_t c = 0; c < suite.configs.size(); ++c) {
    for (size_t e = 0; e < episodes.size(); ++e, ++index) {
      if (sharded && static_cast<int>(index % options.shard_count) != options.shard_index - 1) continue;
      if (!done.rows.count({suite.configs[c].name, episodes[e].id})) todo.push_back({c, e});
    }
  }
  report.resumed = static_cast<int>(done.rows.size());

  PartialWriter writer(report.out_dir);
  std::mutex mutex;  // guards the writer, `done` and the counters
  // Scenes: each loaded once, under its own lock (not the results lock: other
  // workers go on writing rows meanwhile), and dropped when no row left to run
  // needs it.
  struct SceneSlot {
    std::mutex mutex;
    std::shared_ptr<const sim::SceneModel> scene;
    int remaining = 0;
  };
  std::map<std::string, SceneSlot> slots;
  for (const Item& item : todo) ++slots[episodes[item.episode].scene].remaining;
  std::atomic<size_t> next{0};
  size_t finished = 0;
  std::string write_error;  // the first failed append (guarded by `mutex`)
  Progress progress(suite.name + (sharded ? " " + shard_text : ""), todo.size(), options.progress);
  auto work = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const SuiteConfig& cfg = suite.configs[todo[i].config];
      const sim::Episode& ep = episodes[todo[i].episode];
      EpisodeSettings settings;
      settings.policy = cfg.policy;
      settings.params = cfg.params;
      settings.seed = suite.seed ^ scenes::Fnv1a64(ep.id) ^ (scenes::Fnv1a64(cfg.name) << 1);
      settings.max_steps = suite.max_steps;
      settings.success_distance = suite.success_distance;
      settings.detector = suite.detector;
      EpisodeResult result;
      SceneSlot& slot = slots.at(ep.scene);
      try {
        std::shared_ptr<const sim::SceneModel> scene;
        {
          std::lock_guard<std::mutex> lock(slot.mutex);
          if (!slot.scene) slot.scene = sim::SceneModel::Load((fs::path(folder) / ep.scene).string());
          scene = slot.scene;
        }
        result = RunEpisode(scene, ep, settings);
      } catch (const std::exception& e) {  // the scene would not load
        result.failure = e.what();
        result.metrics.dtg = ep.d0;
      }
      {
        std::lock_guard<std::mutex> lock(slot.mutex);
        if (--slot.remaining == 0) slot.scene.reset();
      }
      const std::string row = EpisodeRow(suite, cfg, ep, settings.seed, result);
      const std::string timing = TimingRow(cfg, ep, result);
      const std::string trajectory = TrajectoryLine(cfg, ep, result);
      std::lock_guard<std::mutex> lock(mutex);
      if (!write_error.empty()) return;
      try {
        writer.Append(row, timing, trajectory);
      } catch (const std::exception& e) {  // a full disk: stop every worker, keep what is on disk
        write_error = e.what();
        next = todo.size();
        return;
      }
      const RowKey key{cfg.name, ep.id};
      done.rows[key] = row;
      done.timing[key] = timing;
      done.trajectories[key] = trajectory;
      ++report.ran;
      progress.Tick(++finished);
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, options.workers); ++w) threads.emplace_back(work);
  for (auto& t : threads) t.join();
  if (!write_error.empty()) throw IoError(report.out_dir + ": the run stopped: " + write_error);

  nlohmann::json info = {{"workers", options.workers}};
  info["settings"] = nlohmann::json::object();
  for (const auto& [name, s] : now) info["settings"][name] = s;
  if (sharded) info["shard"] = shard_text;
  const WrittenResults w = WriteResults(suite, ids, done, report.out_dir, info);
  report.rows = w.rows;
  report.failures = w.failures;
  report.missing = w.missing;
  return report;
}

}  // namespace zsn::bench
