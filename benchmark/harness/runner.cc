#include "benchmark/harness/runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "benchmark/harness/build_info.h"
#include "benchmark/harness/progress.h"
#include "benchmark/harness/results.h"
#include "benchmark/harness/row_settings.h"
#include "benchmark/harness/run_episode.h"
#include "benchmark/harness/suite_run.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "sim/env/episode.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::string SeededEpisodeId(const std::string& episode_id, uint64_t seed) {
  return episode_id + "@s" + std::to_string(seed);
}

std::pair<std::string, std::optional<uint64_t>> SplitSeededEpisodeId(const std::string& row_id) {
  const size_t at = row_id.rfind("@s");
  if (at == std::string::npos || at + 2 >= row_id.size()) return {row_id, std::nullopt};
  const std::string digits = row_id.substr(at + 2);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 19) return {row_id, std::nullopt};
  return {row_id.substr(0, at), std::stoull(digits)};
}

uint64_t RowSeed(const Suite& suite, const std::string& episode_id) {
  if (suite.seeds.empty()) return suite.seed ^ scenes::Fnv1a64(episode_id);  // any id as it is, '@s' or not
  const auto [id, seed] = SplitSeededEpisodeId(episode_id);
  return seed.value_or(suite.seed) ^ scenes::Fnv1a64(id);
}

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

SuiteRun::SuiteRun(const Suite& suite, const RunOptions& options) : suite_(suite), options_(options) {
  if (options.shard_count < 1 || options.shard_index < 1 || options.shard_index > options.shard_count) {
    throw Error("shard " + std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count) +
                ": K must be between 1 and N");
  }
  const std::string cache = options.cache_dir.empty() ? scenes::DefaultCacheDir() : options.cache_dir;
  folder_ = scenes::DatasetFolder(suite.dataset, cache);
  if (!fs::exists(fs::path(folder_) / "dataset.json")) {
    throw Error(suite.path + ": suite.dataset: no data set '" + suite.dataset + "' (looked in " + folder_ +
                "); make it with zsonbench scenes build " + suite.dataset);
  }
  const std::string episodes_path = (fs::path(folder_) / suite.episodes).string();
  if (!fs::exists(episodes_path)) {
    throw Error(suite.path + ": suite.episodes: " + episodes_path + " does not exist; make it with zsonbench episodes make " +
                suite.dataset);
  }
  episodes_ = sim::ReadEpisodes(episodes_path);
  if (suite.limit > 0 && static_cast<int>(episodes_.size()) > suite.limit) episodes_.resize(suite.limit);
  if (!suite.seeds.empty()) {  // every episode once under each seed, its seeds side by side
    std::vector<sim::Episode> seeded;
    for (const sim::Episode& e : episodes_) {
      if (SplitSeededEpisodeId(e.id).second) {
        throw Error(episodes_path + ": episode '" + e.id + "' ends like a seeded row id (@s<number>); with suite.seeds " +
                    "its rows could not be told apart: rename it or run without seeds");
      }
      for (uint64_t seed : suite.seeds) {
        seeded.push_back(e);
        seeded.back().id = SeededEpisodeId(e.id, seed);
      }
    }
    episodes_ = std::move(seeded);
  }
  for (const sim::Episode& e : episodes_) ids_.push_back(e.id);
  report_.out_dir = options.out_dir;
  if (report_.out_dir.empty()) {
    fs::path p = fs::path("results") / suite.name;
    if (options.shard_count > 1) {
      p /= "shard-" + std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count);
    }
    report_.out_dir = p.string();
  }
}

std::string SuiteRun::progress_label() const {
  if (options_.shard_count <= 1) return suite_.name;
  return suite_.name + " " + std::to_string(options_.shard_index) + "/" + std::to_string(options_.shard_count);
}

std::string SuiteRun::EstimateLine(int workers) const {
  // Seconds a row of each configuration: the mean of its rows already in the
  // folder (all parts of timing.csv), else a guess from the policy's time a
  // step on the project's 2-core VM with both workers busy
  // (docs/performance.md) and 20 steps per metre of d0, within max_steps.
  std::map<std::string, std::pair<double, int>> measured;  // configuration -> (seconds, rows)
  const std::vector<std::string> header = SplitCsvLine(kTimingHeader);
  std::vector<size_t> parts;  // all of a row: the simulator's parts and the agent's
  for (const char* name : {"physics_s", "render_s", "detect_s", "agent_s"}) {
    parts.push_back(static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin()));
  }
  for (const auto& [key, line] : done_.timing) {
    const std::vector<std::string> f = SplitCsvLine(line);
    if (f.size() != header.size()) continue;
    double total = 0.0;
    try {
      for (size_t i : parts) total += std::stod(f[i]);
    } catch (const std::exception&) {
      continue;
    }
    auto& m = measured[key.first];
    m.first += total;
    ++m.second;
  }
  auto guess_ms = [](const std::string& policy) {
    if (policy == "eam-frontier") return 14.0;
    if (policy == "eam-mhr") return 11.0;
    if (policy == "esc") return 9.0;
    return 8.0;
  };
  double seconds = 0.0;
  int guessed = 0;
  for (const RowItem& item : todo_) {
    const SuiteConfig& c = suite_.configs[item.config];
    const auto m = measured.find(c.name);
    if (m != measured.end() && m->second.second > 0) {
      seconds += m->second.first / m->second.second;
    } else {
      const double steps = std::min<double>(MaxSteps(suite_, suite_.configs[item.config]), 20.0 * episodes_[item.episode].d0 + 10.0);
      seconds += guess_ms(c.policy) * 1e-3 * steps;
      ++guessed;
    }
  }
  seconds /= std::max(1, std::min<int>(workers, static_cast<int>(std::max<size_t>(1, todo_.size()))));
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %zu rows to run (%d resumed), estimated %.0f min with %d worker%s (%s)",
                progress_label().c_str(), todo_.size(), report_.resumed, seconds / 60.0, workers, workers == 1 ? "" : "s",
                guessed == 0                               ? "from the times of the rows already here"
                : guessed == static_cast<int>(todo_.size()) ? "a guess per policy and d0: no rows here yet"
                                                           : "from the rows here where there are some, else a guess per policy");
  return buf;
}

void SuiteRun::Prepare() {
  fs::create_directories(report_.out_dir);
  // Resume: rows already done, if made under the settings of now.
  ReadPartials(report_.out_dir, done_);
  std::string dataset_hash;
  try {
    dataset_hash = nlohmann::json::parse(scenes::ReadFile((fs::path(folder_) / "dataset.json").string()))
                       .value("fnv1a64", std::string());
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(folder_ + "/dataset.json: " + e.what());
  }
  const std::string episodes_hash =
      scenes::Fnv1a64Hex(scenes::ReadFile((fs::path(folder_) / suite_.episodes).string()));
  std::map<std::string, nlohmann::json> recorded = ReadRecordedSettings(report_.out_dir);
  std::string changed;
  std::set<std::string> stale;
  for (const SuiteConfig& c : suite_.configs) {
    now_[c.name] = RowSettings(suite_, c, dataset_hash, episodes_hash);
    int rows = 0;
    for (const auto& [key, row] : done_.rows) rows += key.first == c.name;
    if (rows == 0) continue;
    auto it = recorded.find(c.name);
    std::vector<std::string> what;
    if (it == recorded.end()) {
      what.push_back("its settings were not recorded (a run from before " + std::string(kSettingsFile) + ")");
    } else {
      what = SettingsChanges(it->second, now_[c.name]);
    }
    if (what.empty()) continue;
    stale.insert(c.name);
    changed += "\n  configuration '" + c.name + "' (" + std::to_string(rows) + " rows):";
    for (const std::string& w : what) changed += "\n    " + w;
  }
  if (!stale.empty()) {
    if (!options_.force) {
      throw Error(report_.out_dir + ": rows there were made under other settings than " + suite_.path + " has now:" +
                  changed + "\nrun again with --force to drop those rows and run them again, or into another folder (--out)");
    }
    for (ResultSet::Lines* lines : {&done_.rows, &done_.timing, &done_.trajectories}) {
      for (auto it = lines->begin(); it != lines->end();) {
        if (stale.count(it->first.first)) {
          report_.dropped += lines == &done_.rows;
          it = lines->erase(it);
        } else {
          ++it;
        }
      }
    }
    WritePartials(report_.out_dir, done_);
  }
  size_t index = 0;
  std::set<std::string> to_run;
  for (size_t c = 0; c < suite_.configs.size(); ++c) {
    for (size_t e = 0; e < episodes_.size(); ++e, ++index) {
      if (options_.shard_count > 1 && static_cast<int>(index % options_.shard_count) != options_.shard_index - 1) {
        continue;
      }
      if (!done_.rows.count({suite_.configs[c].name, episodes_[e].id})) {
        todo_.push_back({c, e});
        to_run.insert(suite_.configs[c].name);
      }
    }
  }
  // The builds of each configuration's rows: those of the rows kept, and this one if it runs rows.
  for (auto& [name, s] : now_) {
    int kept = 0;
    for (const auto& [key, row] : done_.rows) kept += key.first == name;
    std::vector<std::string> builds;
    if (kept > 0) {
      const auto it = recorded.find(name);
      if (it != recorded.end()) builds = RecordedBuilds(it->second);
      if (builds.empty()) builds.push_back("(not recorded)");
    }
    if (to_run.count(name)) builds = JoinBuilds(builds, {GitRevision()});
    if (builds.size() > 1) {
      std::string list;
      for (const std::string& b : builds) list += (list.empty() ? "" : ", ") + b;
      report_.warnings.push_back("configuration '" + name + "': its rows come from more than one build (" + list +
                                 "; " + std::to_string(kept) +
                                 " kept from before). The code revision is not a setting, so they were kept; if "
                                 "the code changed what they do, run into a new folder (--out)");
    }
    s[kBuildsKey] = builds;
    recorded[name] = s;
  }
  WriteRecordedSettings(report_.out_dir, recorded);
  report_.resumed = static_cast<int>(done_.rows.size());
  writer_ = std::make_unique<PartialWriter>(report_.out_dir);
}

std::string SuiteRun::ScenePath(const RowItem& item) const {
  return (fs::path(folder_) / episodes_.at(item.episode).scene).string();
}

RowOutput SuiteRun::Run(const RowItem& item, const std::shared_ptr<const sim::SceneModel>& scene,
                        const std::string& load_error, sim::RendererCache* renderers) const {
  const SuiteConfig& cfg = suite_.configs.at(item.config);
  const sim::Episode& ep = episodes_.at(item.episode);
  EpisodeSettings settings;
  settings.policy = cfg.policy;
  settings.params = cfg.params;
  settings.seed = RowSeed(suite_, ep.id);
  settings.max_steps = MaxSteps(suite_, cfg);
  settings.success_distance = suite_.success_distance;
  settings.detector = Detector(suite_, cfg);
  settings.oracles = cfg.oracles;
  settings.renderers = renderers;
  EpisodeResult result;
  if (!scene) {  // the scene would not load
    result.failure = load_error.empty() ? "the scene would not load" : load_error;
    result.outcome.d0 = ep.d0;
    result.metrics.dtg = ep.d0;
  } else {
    try {
      result = RunEpisode(scene, ep, settings);
    } catch (const std::exception& e) {
      result = EpisodeResult();
      result.failure = e.what();
      result.outcome.d0 = ep.d0;
      result.metrics.dtg = ep.d0;
    }
  }
  return {EpisodeRow(suite_, cfg, ep, settings.seed, result), TimingRow(cfg, ep, result),
          TrajectoryLine(cfg, ep, result)};
}

void SuiteRun::Record(const RowItem& item, const RowOutput& out) {
  writer_->Append(out.row, out.timing, out.trajectory);
  const RowKey key{suite_.configs.at(item.config).name, episodes_.at(item.episode).id};
  done_.rows[key] = out.row;
  done_.timing[key] = out.timing;
  done_.trajectories[key] = out.trajectory;
  ++report_.ran;
}

RunReport SuiteRun::Finish(nlohmann::json info) {
  writer_.reset();
  info["settings"] = nlohmann::json::object();
  for (const auto& [name, s] : now_) info["settings"][name] = s;
  if (options_.shard_count > 1) {
    info["shard"] = std::to_string(options_.shard_index) + "/" + std::to_string(options_.shard_count);
  }
  const WrittenResults w = WriteResults(suite_, ids_, done_, report_.out_dir, info);
  report_.rows = w.rows;
  report_.failures = w.failures;
  report_.missing = w.missing;
  return report_;
}

RunReport RunSuite(const Suite& suite, const RunOptions& options) {
  SuiteRun run(suite, options);
  run.Prepare();
  const std::vector<RowItem>& todo = run.todo();
  std::mutex mutex;  // guards the run's records and the counters
  // Scenes: each loaded once, under its own lock (not the results lock: other
  // workers go on writing rows meanwhile), and dropped when no row left to run
  // needs it.
  struct SceneSlot {
    std::mutex mutex;
    std::shared_ptr<const sim::SceneModel> scene;
    int remaining = 0;
  };
  std::map<std::string, SceneSlot> slots;
  for (const RowItem& item : todo) ++slots[run.episode(item).scene].remaining;
  std::atomic<size_t> next{0};
  size_t finished = 0;
  std::string write_error;  // the first failed append (guarded by `mutex`)
  for (const std::string& w : run.report().warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (options.progress) std::fprintf(stderr, "%s\n", run.EstimateLine(options.workers).c_str());
  Progress progress(run.progress_label(), todo.size(), options.progress);
  auto work = [&] {
    sim::RendererCache renderers;  // this worker's: rows of one house follow each other (config-major order)
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      SceneSlot& slot = slots.at(run.episode(todo[i]).scene);
      std::shared_ptr<const sim::SceneModel> scene;
      std::string load_error;
      try {
        std::lock_guard<std::mutex> lock(slot.mutex);
        if (!slot.scene) slot.scene = sim::SceneModel::Load(run.ScenePath(todo[i]));
        scene = slot.scene;
      } catch (const std::exception& e) {
        load_error = e.what();
      }
      const RowOutput out = run.Run(todo[i], scene, load_error, &renderers);
      scene.reset();
      {
        std::lock_guard<std::mutex> lock(slot.mutex);
        if (--slot.remaining == 0) slot.scene.reset();
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (!write_error.empty()) return;
      try {
        run.Record(todo[i], out);
      } catch (const std::exception& e) {  // a full disk: stop every worker, keep what is on disk
        write_error = e.what();
        next = todo.size();
        return;
      }
      progress.Tick(++finished);
      if (options.after_row) options.after_row(static_cast<int>(finished));
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, options.workers); ++w) threads.emplace_back(work);
  for (auto& t : threads) t.join();
  if (!write_error.empty()) throw IoError(run.report().out_dir + ": the run stopped: " + write_error);
  return run.Finish({{"workers", options.workers}});
}

}  // namespace zsn::bench
