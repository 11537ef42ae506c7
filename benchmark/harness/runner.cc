#include "benchmark/harness/runner.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "agent/policies/policy.h"
#include "benchmark/metrics/metrics.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "sim/api/error.h"
#include "sim/api/log.h"
#include "sim/env/env.h"
#include "sim/env/episode.h"

#ifndef ZSN_GIT_REVISION
#define ZSN_GIT_REVISION "unknown"
#endif

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

const char* kHeader =
    "config,policy,params,episode_id,scene,target,seed,max_steps,success_distance,d0,steps,called_stop,success,"
    "spl,soft_spl,dtg,path_length,collisions,stop_reason,failure_reason";

std::string Field(const std::string& s) { return scenes::CsvField(s); }

std::string Num(double v) {
  if (std::isinf(v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string ParamsText(const SuiteConfig& c) {
  std::string out;
  for (const auto& [k, v] : c.params) out += (out.empty() ? "" : ";") + k + "=" + Num(v);
  return out;
}

// The fields of one CSV line (quotes as Field writes them).
std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  fields.push_back(cur);
  return fields;
}

// (configuration, episode id): the 1st and 4th fields.
std::pair<std::string, std::string> KeyOf(const std::string& row) {
  const std::vector<std::string> f = SplitCsvLine(row);
  return {f.size() > 0 ? f[0] : "", f.size() > 3 ? f[3] : ""};
}

struct Item {
  size_t config;
  size_t episode;
};

struct Result {
  std::string row;     // episodes.csv line (no newline)
  std::string timing;  // timing.csv line
  bool failed = false;
  bool success = false;
  double spl = 0, soft_spl = 0, dtg = 0;
  api::ObjectCategory target = api::ObjectCategory::kChair;
};

}  // namespace

RunReport RunSuite(const Suite& suite, const RunOptions& options) {
  auto log = Log("benchmark");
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

  RunReport report;
  report.out_dir = options.out_dir.empty() ? (fs::path("results") / suite.name).string() : options.out_dir;
  fs::create_directories(report.out_dir);
  const std::string partial_path = (fs::path(report.out_dir) / "rows.partial.csv").string();
  const std::string timing_partial = (fs::path(report.out_dir) / "timing.partial.csv").string();

  // Resume: rows already done.
  std::map<std::pair<std::string, std::string>, std::string> done_rows, done_timing;
  // Only whole lines count: a row cut short by a crash (no newline) is redone.
  auto read_rows = [](const std::string& path, std::map<std::pair<std::string, std::string>, std::string>& into) {
    if (!fs::exists(path)) return;
    const std::string text = scenes::ReadFile(path);
    size_t begin = 0;
    for (size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
      const std::string line = text.substr(begin, end - begin);
      if (line.empty() || line.rfind("config,", 0) == 0) continue;
      into[KeyOf(line)] = line;
    }
    if (begin < text.size()) {
      // Make the file end with a newline again, so appended rows start on their own line.
      FILE* f = std::fopen(path.c_str(), "a");
      if (f) {
        std::fputc('\n', f);
        std::fclose(f);
      }
    }
  };
  read_rows(partial_path, done_rows);
  read_rows(timing_partial, done_timing);
  std::vector<Item> todo;
  for (size_t c = 0; c < suite.configs.size(); ++c) {
    for (size_t e = 0; e < episodes.size(); ++e) {
      if (!done_rows.count({suite.configs[c].name, episodes[e].id})) todo.push_back({c, e});
    }
  }
  report.resumed = static_cast<int>(done_rows.size());

  // Append-only partial files, one line and a flush per finished row.
  FILE* partial = std::fopen(partial_path.c_str(), "a");
  FILE* tpartial = std::fopen(timing_partial.c_str(), "a");
  if (!partial || !tpartial) throw IoError(report.out_dir + ": cannot open the partial result files");
  if (std::ftell(partial) == 0) std::fprintf(partial, "%s\n", kHeader);
  if (std::ftell(tpartial) == 0) std::fprintf(tpartial, "config,policy,params,episode_id,physics_s,render_s,agent_s\n");
  std::fflush(partial);
  std::fflush(tpartial);

  std::mutex mutex;  // guards the files, the scene cache and the counters
  std::map<std::string, std::shared_ptr<const sim::SceneModel>> scenes_loaded;
  std::atomic<size_t> next{0};
  int finished = 0;
  const auto start = std::chrono::steady_clock::now();
  auto work = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const SuiteConfig& cfg = suite.configs[todo[i].config];
      const sim::Episode& ep = episodes[todo[i].episode];
      const uint64_t seed = suite.seed ^ scenes::Fnv1a64(ep.id) ^ (scenes::Fnv1a64(cfg.name) << 1);
      std::string failure;
      EpisodeOutcome out;
      out.d0 = ep.d0;
      std::string stop_reason;
      double agent_s = 0, physics_s = 0, render_s = 0;
      try {
        std::shared_ptr<const sim::SceneModel> scene;
        {
          std::lock_guard<std::mutex> lock(mutex);
          auto& s = scenes_loaded[ep.scene];
          if (!s) s = sim::SceneModel::Load((fs::path(folder) / ep.scene).string());
          scene = s;
        }
        sim::EnvConfig ec;
        ec.max_steps = suite.max_steps;
        sim::Env env(scene, ec);
        api::Observation o = env.Reset(ep);
        auto policy = agent::PolicyRegistry::Default().Make(cfg.policy, cfg.params);
        agent::Task task;
        task.target = ep.target;
        task.sensor = ec.sensor;
        task.seed = seed;
        for (const scenes::ObjectInstance& obj : scene->layout().objects) task.semantics[obj.id] = obj.category;
        policy->Reset(task, o);
        while (!env.done()) {
          const auto t0 = std::chrono::steady_clock::now();
          const api::Action a = policy->Act(o);
          agent_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          o = env.Step(a);
        }
        out.called_stop = env.called_stop();
        out.final_distance = scene->nav().GeodesicToCategory(o.pose.x, o.pose.y, ep.target);
        out.path_length = env.path_length();
        out.steps = env.steps();
        out.collisions = env.collisions();
        stop_reason = policy->stop_reason();
        physics_s = env.timing().physics;
        render_s = env.timing().render;
      } catch (const std::exception& e) {
        failure = e.what();
      }
      const EpisodeMetrics m = ComputeMetrics(out, suite.success_distance);
      std::ostringstream row;
      row << Field(cfg.name) << ',' << Field(cfg.policy) << ',' << Field(ParamsText(cfg)) << ',' << Field(ep.id) << ','
          << Field(ep.scene) << ',' << api::ObjectCategoryName(ep.target) << ',' << seed << ',' << suite.max_steps << ','
          << Num(suite.success_distance) << ',' << Num(ep.d0) << ',' << out.steps << ',' << (out.called_stop ? 1 : 0)
          << ',' << (failure.empty() && m.success ? 1 : 0) << ',' << Num(failure.empty() ? m.spl : 0.0) << ','
          << Num(failure.empty() ? m.soft_spl : 0.0) << ',' << Num(failure.empty() ? m.dtg : ep.d0) << ','
          << Num(out.path_length) << ',' << out.collisions << ',' << Field(stop_reason) << ',' << Field(failure);
      std::ostringstream timing;
      timing << Field(cfg.name) << ',' << Field(cfg.policy) << ',' << Field(ParamsText(cfg)) << ',' << Field(ep.id)
             << ',' << Num(physics_s) << ',' << Num(render_s) << ',' << Num(agent_s);
      std::lock_guard<std::mutex> lock(mutex);
      std::fprintf(partial, "%s\n", row.str().c_str());
      std::fflush(partial);
      ::fsync(fileno(partial));
      std::fprintf(tpartial, "%s\n", timing.str().c_str());
      std::fflush(tpartial);
      done_rows[{cfg.name, ep.id}] = row.str();
      done_timing[{cfg.name, ep.id}] = timing.str();
      ++report.ran;
      ++finished;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      log->info("{}: {}/{} episodes, {:.2f} episodes/s, ETA {:.0f} s", suite.name, finished, todo.size(),
                finished / secs, (todo.size() - finished) * secs / finished);
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, options.workers); ++w) threads.emplace_back(work);
  for (auto& t : threads) t.join();
  std::fclose(partial);
  std::fclose(tpartial);

  // Final files in suite order.
  std::string csv = std::string(kHeader) + "\n", tcsv = "config,policy,params,episode_id,physics_s,render_s,agent_s\n";
  std::map<std::string, std::map<std::string, std::vector<double>>> per_config;  // config -> metric -> values
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::vector<double>>> per_category;
  for (const SuiteConfig& cfg : suite.configs) {
    for (const sim::Episode& ep : episodes) {
      auto it = done_rows.find({cfg.name, ep.id});
      if (it == done_rows.end()) continue;
      csv += it->second + "\n";
      auto t = done_timing.find({cfg.name, ep.id});
      if (t != done_timing.end()) tcsv += t->second + "\n";
      ++report.rows;
      // Metrics back from the row: success, spl, soft_spl, dtg (fields 13..16), failure (20).
      const std::vector<std::string> f = SplitCsvLine(it->second);
      if (f.size() < 20) continue;
      if (!f[19].empty()) ++report.failures;
      const double dtg = f[15] == "inf" ? ep.d0 : std::stod(f[15]);
      for (auto* bucket : {&per_config[cfg.name], &per_category[{cfg.name, f[5]}]}) {
        (*bucket)["sr"].push_back(std::stod(f[12]));
        (*bucket)["spl"].push_back(std::stod(f[13]));
        (*bucket)["soft_spl"].push_back(std::stod(f[14]));
        (*bucket)["dtg"].push_back(dtg);
      }
    }
  }
  scenes::WriteFileAtomic((fs::path(report.out_dir) / "episodes.csv").string(), csv);
  scenes::WriteFileAtomic((fs::path(report.out_dir) / "timing.csv").string(), tcsv);
  std::string summary = "config,target,n,sr,sr_lo,sr_hi,spl,spl_lo,spl_hi,soft_spl,soft_spl_lo,soft_spl_hi,dtg,dtg_lo,dtg_hi\n";
  auto add = [&](const std::string& config, const std::string& target, std::map<std::string, std::vector<double>>& m) {
    summary += Field(config) + "," + target;
    bool first = true;
    for (const char* k : {"sr", "spl", "soft_spl", "dtg"}) {
      const MeanInterval mi = BootstrapMean(m[k], suite.seed + 7);
      if (first) summary += "," + std::to_string(mi.n);
      first = false;
      summary += "," + Num(mi.mean) + "," + Num(mi.lo) + "," + Num(mi.hi);
    }
    summary += "\n";
  };
  for (const SuiteConfig& cfg : suite.configs) {
    if (per_config.count(cfg.name)) add(cfg.name, "all", per_config[cfg.name]);
    for (auto& [key, m] : per_category) {
      if (key.first == cfg.name) add(cfg.name, key.second, m);
    }
  }
  scenes::WriteFileAtomic((fs::path(report.out_dir) / "summary.csv").string(), summary);

  nlohmann::json configs = nlohmann::json::array();
  for (const SuiteConfig& c : suite.configs) configs.push_back({{"name", c.name}, {"policy", c.policy}, {"params", c.params}});
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  const nlohmann::json run = {{"suite", {{"file", suite.path}, {"name", suite.name}, {"dataset", suite.dataset},
                                         {"episodes", suite.episodes}, {"limit", suite.limit}, {"seed", suite.seed},
                                         {"max_steps", suite.max_steps}, {"success_distance", suite.success_distance},
                                         {"configs", configs}}},
                              {"git_revision", ZSN_GIT_REVISION},
                              {"workers", options.workers},
                              {"host", host},
                              {"episodes", episodes.size()},
                              {"rows", report.rows},
                              {"failures", report.failures}};
  scenes::WriteFileAtomic((fs::path(report.out_dir) / "run.json").string(), run.dump(1) + "\n");
  return report;
}

}  // namespace zsn::bench
