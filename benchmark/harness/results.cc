#include "benchmark/harness/results.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <opencv2/core/version.hpp>

#include "agent/mapping/occupancy_map.h"
#include "agent/planning/path_planner.h"
#include "agent/sbert/bert.h"
#include "benchmark/harness/build_info.h"
#include "benchmark/harness/calibration.h"
#include "benchmark/harness/machine_info.h"
#include "benchmark/harness/controls.h"
#include "benchmark/harness/decisions.h"
#include "benchmark/harness/oracles.h"
#include "benchmark/harness/paired.h"
#include "benchmark/harness/row_settings.h"
#include "benchmark/harness/taxonomy.h"
#include "benchmark/metrics/clustered.h"
#include "scenes/layout/file_io.h"
#include "scenes/mesh/scene_file.h"
#include "sim/physics/robot_world.h"
#include "sim/render/renderer.h"
#include "core/error.h"

#ifndef ZSN_VERSION
#define ZSN_VERSION "unknown"
#endif

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

const char* const kRowsPartial = "rows.partial.csv";
const char* const kTimingPartial = "timing.partial.csv";
const char* const kTrajectoriesPartial = "trajectories.partial.jsonl";

std::string Field(const std::string& s) { return scenes::CsvField(s); }

std::string Num(double v) { return CsvNum(v); }

double Mm(double v) { return std::round(v * 1000.0) / 1000.0; }

// (configuration, episode id) of an episodes.csv or timing.csv line: fields 1 and 4.
RowKey CsvKey(const std::string& line) {
  const std::vector<std::string> f = SplitCsvLine(line);
  return {f.size() > 0 ? f[0] : "", f.size() > 3 ? f[3] : ""};
}

RowKey JsonKey(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line);
  return {j.at("config").get<std::string>(), j.at("episode_id").get<std::string>()};
}

// Whole lines of `path` other than its header (the first line, when it
// starts with `header_prefix`; a row whose configuration is named like a
// header field is still a row). A cut last line (a crash in the middle of a
// write) is dropped from the file itself, so that rows appended later start
// on a line of their own and no later resume reads the cut piece as whole.
template <typename KeyFn>
void ReadLines(const std::string& path, const std::string& header_prefix, KeyFn key,
               std::map<RowKey, std::string>& into) {
  if (!fs::exists(path)) return;
  const std::string text = scenes::ReadFile(path);
  size_t begin = 0;
  bool first = true;
  for (size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    const std::string line = text.substr(begin, end - begin);
    const bool header = first && !header_prefix.empty() && line.rfind(header_prefix, 0) == 0;
    first = false;
    if (line.empty() || header) continue;
    into[key(line)] = line;
  }
  if (begin < text.size()) {
    std::error_code ec;
    fs::resize_file(path, begin, ec);
    if (ec) throw IoError(path + ": cannot drop the cut last line: " + ec.message());
  }
}

FILE* OpenAppend(const std::string& path, const char* header) {
  FILE* f = std::fopen(path.c_str(), "a");
  if (!f) throw IoError(path + ": cannot open for appending");
  if (header && std::ftell(f) == 0) std::fprintf(f, "%s\n", header);
  std::fflush(f);
  return f;
}

}  // namespace

const char* const kEpisodesHeader =
    "config,policy,params,episode_id,scene,target,seed,max_steps,success_distance,d0,steps,called_stop,success,"
    "spl,soft_spl,dtg,path_length,collisions,stop_reason,failure_reason,forward_steps,turn_steps,look_around_steps,"
    "replans,recoveries,frontiers_chosen,target_seen_step,path_after_seen,observed_share,suc,epp,suc_no_living,"
    "predicted_precision,reasoner_calls,reasoner_failures,reasoner_fallbacks,reasoner_cache_hits,reasoner_tokens,"
    "first_detection_step,first_detection_distance,true_detection_step,true_detection_distance,"
    "path_after_true_detection,believed_step,believed_distance,path_after_believed,true_believed_step,"
    "true_believed_distance,true_detections,confused_detections,false_detections,dropped_not_believed,"
    "dropped_unreachable,dropped_lost,dropped_candidate_steps,stop_target,privileged,house_rooms,target_instances,"
    "rooms_to_target,decisions,decisions_unlike_nearest,rooms_before_target";
const char* const kTimingHeader =
    "config,policy,params,episode_id,steps,physics_s,render_s,detect_s,perception_s,mapping_s,planning_s,eam_s,"
    "reasoning_s,agent_s";

std::string ParamsText(const SuiteConfig& c) {
  std::string out;
  for (const auto& [k, v] : c.params) out += (out.empty() ? "" : ";") + k + "=" + v.ToString();
  return out;
}

std::string EpisodeRow(const Suite& suite, const SuiteConfig& cfg, const sim::Episode& ep, uint64_t seed,
                       const EpisodeResult& r) {
  const bool ok = r.failure.empty();
  const EpisodeMetrics& m = r.metrics;
  std::string row;
  row += Field(cfg.name) + ',' + Field(cfg.policy) + ',' + Field(ParamsText(cfg)) + ',' + Field(ep.id) + ',';
  row += Field(ep.scene) + ',' + std::string(api::ObjectCategoryName(ep.target)) + ',' + std::to_string(seed) + ',';
  row += std::to_string(MaxSteps(suite, cfg)) + ',' + Num(suite.success_distance) + ',' + Num(r.outcome.d0) + ',';
  row += std::to_string(r.outcome.steps) + ',' + (r.outcome.called_stop ? "1" : "0") + ',';
  row += std::string(ok && m.success ? "1" : "0") + ',' + Num(ok ? m.spl : 0.0) + ',' + Num(ok ? m.soft_spl : 0.0) + ',';
  row += Num(ok ? m.dtg : r.outcome.d0) + ',' + Num(r.outcome.path_length) + ',' + std::to_string(r.outcome.collisions) + ',';
  row += Field(r.stop_reason) + ',' + Field(!r.failure.empty() ? "error: " + r.failure : r.failure_reason);
  const EpisodeTelemetry& t = r.telemetry;
  for (int v : {t.forward_steps, t.turn_steps, t.policy.look_around_steps, t.policy.replans, t.policy.recoveries,
                t.policy.frontiers_chosen, t.policy.target_first_seen_step}) {
    row += ',' + std::to_string(v);
  }
  row += ',' + Num(t.path_after_seen) + ',' + Num(t.observed_share);
  // Room-map scores: empty for a policy without one (or nothing observed in a room).
  auto opt = [&](double v) { return t.has_room_map && std::isfinite(v) ? Num(v) : std::string(); };
  row += ',' + opt(t.room.suc) + ',' + opt(t.room.epp) + ',' + opt(t.room.suc_no_living) + ',' +
         opt(t.room.predicted_precision);
  // The reasoner's counts: empty for a policy without one.
  const agent::ReasoningStats& q = t.policy.reasoning;
  for (long v : {static_cast<long>(q.calls), static_cast<long>(q.failures), static_cast<long>(q.fallbacks),
                 static_cast<long>(q.cache_hits), q.tokens}) {
    row += ',' + (q.active ? std::to_string(v) : std::string());
  }
  // The target's sightings and the agent's beliefs (ground truth's judgement; empty distances: never).
  auto sighting = [](const Sighting& x) {
    return std::to_string(x.step) + ',' + (x.step >= 0 && std::isfinite(x.distance) ? Num(x.distance) : std::string());
  };
  row += ',' + sighting(t.seen) + ',' + sighting(t.true_seen) + ',' + Num(t.path_after_true_seen);
  row += ',' + sighting(t.believed) + ',' + Num(t.path_after_believed) + ',' + sighting(t.true_believed);
  for (int v : {t.true_detections, t.confused_detections, t.false_detections, t.policy.dropped_not_believed,
                t.policy.dropped_unreachable, t.policy.dropped_lost, t.policy.dropped_candidate_steps}) {
    row += ',' + std::to_string(v);
  }
  row += ',' + std::string(TargetTruthName(t.stop_target));
  // Privileged rows name their oracles; the episode's context (ground truth) for the breakdowns.
  row += ',' + Field(OracleText(cfg.oracles));
  // (empty for a row whose scene did not load: a house has rooms)
  for (int v : {r.context.house_rooms, r.context.target_instances, r.context.rooms_to_target}) {
    row += ',' + (r.context.house_rooms > 0 ? std::to_string(v) : std::string());
  }
  // The goal strategy's decisions, and the rooms entered before the target's (empty: not known).
  row += ',' + std::to_string(t.policy.decisions) + ',' + std::to_string(t.policy.decisions_unlike_nearest);
  row += ',' + (r.context.house_rooms > 0 && t.rooms_before_target >= 0 ? std::to_string(t.rooms_before_target) : std::string());
  return row;
}

std::string TimingRow(const SuiteConfig& cfg, const sim::Episode& ep, const EpisodeResult& r) {
  return Field(cfg.name) + ',' + Field(cfg.policy) + ',' + Field(ParamsText(cfg)) + ',' + Field(ep.id) + ',' +
         std::to_string(r.outcome.steps) + ',' + Num(r.physics_s) + ',' + Num(r.render_s) + ',' + Num(r.detect_s) + ',' +
         Num(r.parts.perception) + ',' + Num(r.parts.mapping) + ',' + Num(r.parts.planning) + ',' + Num(r.parts.eam) + ',' + Num(r.parts.reasoning) + ',' + Num(r.agent_s);
}

std::string TrajectoryLine(const SuiteConfig& cfg, const sim::Episode& ep, const EpisodeResult& r) {
  nlohmann::json poses = nlohmann::json::array();
  for (const api::Pose& p : r.trajectory) poses.push_back({Mm(p.x), Mm(p.y), Mm(p.yaw)});
  nlohmann::json line{{"config", cfg.name}, {"episode_id", ep.id}, {"poses", poses}};
  // The exploration goals given a chance: [step, chance, where it led (GoalsLedToTarget)].
  nlohmann::json goals = nlohmann::json::array();
  const std::vector<agent::GoalChoice>& g = r.telemetry.policy.goals;
  for (size_t i = 0; i < g.size() && i < r.telemetry.goals_led.size(); ++i) {
    if (g[i].chance >= 0.0) goals.push_back({g[i].step, std::round(g[i].chance * 1e4) / 1e4, r.telemetry.goals_led[i]});
  }
  if (!goals.empty()) line["goals"] = goals;
  return line.dump();
}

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

int CsvTable::Column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

int CsvTable::Need(const std::string& name) const {
  const int c = Column(name);
  if (c < 0) throw FormatError(where + ": no column '" + name + "'");
  return c;
}

CsvTable ParseCsvTable(const std::string& text, const std::string& where) {
  CsvTable t;
  t.where = where;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw FormatError(where + ": empty (no header)");
  t.header = SplitCsvLine(line);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> f = SplitCsvLine(line);
    if (f.size() != t.header.size()) {
      throw FormatError(where + ":" + std::to_string(number) + ": " + std::to_string(f.size()) +
                        " fields where the header has " + std::to_string(t.header.size()));
    }
    t.rows.push_back(std::move(f));
  }
  return t;
}

CsvTable ReadCsvTable(const std::string& path) { return ParseCsvTable(scenes::ReadFile(path), path); }

std::string CsvNum(double v) {
  if (std::isinf(v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

double CsvNumber(const std::string& s, const std::string& where) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw FormatError(where + ": '" + s + "' is not a number");
}

void ReadPartials(const std::string& dir, ResultSet& into) {
  // The headers' first fields (rows of a configuration named "config" start with "config," too).
  ReadLines((fs::path(dir) / kRowsPartial).string(), "config,policy,params,episode_id,", CsvKey, into.rows);
  ReadLines((fs::path(dir) / kTimingPartial).string(), "config,policy,params,episode_id,", CsvKey, into.timing);
  const std::string traj = (fs::path(dir) / kTrajectoriesPartial).string();
  ReadLines(traj, "", [&traj](const std::string& line) {
    try {
      return JsonKey(line);
    } catch (const std::exception& e) {
      throw FormatError(traj + ": a line that is not a trajectory: " + e.what());
    }
  }, into.trajectories);
}

void WritePartials(const std::string& dir, const ResultSet& set) {
  fs::create_directories(dir);
  auto lines = [](const char* header, const std::map<RowKey, std::string>& m) {
    std::string text = header ? std::string(header) + "\n" : "";
    for (const auto& [key, line] : m) text += line + "\n";
    return text;
  };
  scenes::WriteFileAtomic((fs::path(dir) / kTimingPartial).string(), lines(kTimingHeader, set.timing));
  scenes::WriteFileAtomic((fs::path(dir) / kTrajectoriesPartial).string(), lines(nullptr, set.trajectories));
  scenes::WriteFileAtomic((fs::path(dir) / kRowsPartial).string(), lines(kEpisodesHeader, set.rows));
}

PartialWriter::PartialWriter(const std::string& dir) {
  fs::create_directories(dir);
  rows_ = OpenAppend((fs::path(dir) / kRowsPartial).string(), kEpisodesHeader);
  timing_ = OpenAppend((fs::path(dir) / kTimingPartial).string(), kTimingHeader);
  trajectories_ = OpenAppend((fs::path(dir) / kTrajectoriesPartial).string(), nullptr);
}

PartialWriter::~PartialWriter() {
  for (FILE* f : {rows_, timing_, trajectories_}) {
    if (f) std::fclose(f);
  }
}

void PartialWriter::Append(const std::string& row, const std::string& timing, const std::string& trajectory) {
  // Timing and trajectory first: a row is only counted done once its own line is on disk.
  // A failed write (a full disk) throws: the rows already on disk stay, and a rerun resumes.
  auto put = [](FILE* f, const std::string& line, const char* name, bool sync) {
    errno = 0;
    if (std::fprintf(f, "%s\n", line.c_str()) < 0 || std::fflush(f) != 0 || (sync && ::fsync(fileno(f)) != 0)) {
      throw IoError(std::string(name) + ": cannot append a line (" + std::strerror(errno ? errno : EIO) +
                    "); the rows before it are kept and a rerun resumes after them");
    }
  };
  put(timing_, timing, kTimingPartial, false);
  put(trajectories_, trajectory, kTrajectoriesPartial, false);
  put(rows_, row, kRowsPartial, true);
}

nlohmann::json SuiteJson(const Suite& suite) {
  nlohmann::json configs = nlohmann::json::array();
  for (const SuiteConfig& c : suite.configs) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : c.params) {
      if (v.is_text()) {
        params[k] = v.text();
      } else {
        params[k] = v.number();
      }
    }
    nlohmann::json config = {{"name", c.name}, {"policy", c.policy}, {"params", params}};
    config["max_steps"] = MaxSteps(suite, c);
    config["detector"] = DetectorJson(Detector(suite, c));
    if (c.privileged()) {
      config["privileged"] = c.oracles;
      config["bounds"] = BoundOf(suite, c);
    }
    configs.push_back(config);
  }
  nlohmann::json sweeps = nlohmann::json::array();
  for (const Sweep& w : suite.sweeps) {
    nlohmann::json points = nlohmann::json::array();
    for (const SweepPoint& p : w.points) points.push_back({{"base", p.base}, {"value", p.value}, {"config", p.config}});
    sweeps.push_back({{"param", w.param}, {"values", w.values}, {"configs", w.bases}, {"houses", w.houses},
                      {"points", points}});
  }
  return {{"file", suite.path},         {"name", suite.name},       {"dataset", suite.dataset},
          {"episodes", suite.episodes}, {"limit", suite.limit},     {"seed", suite.seed}, {"seeds", suite.seeds},
          {"max_steps", suite.max_steps}, {"success_distance", suite.success_distance},
          {"detector", DetectorJson(suite.detector)},
          {"reference", suite.reference.empty() ? suite.configs.front().name : suite.reference},
          {"configs", configs}, {"sweeps", sweeps}};
}

nlohmann::json Provenance() {
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  return {{"git_revision", GitRevision()},
          {"host", host},
          {"machine", MachineInfo()},
          {"versions",
           {{"zsonbench", ZSN_VERSION},
            {"compiler", __VERSION__},
            {"opencv", CV_VERSION},
            {"bullet", sim::BulletVersion()},
            {"ompl", agent::OmplVersion()},
            {"octomap", agent::OctomapVersion()},
            {"assimp", scenes::AssimpVersion()},
            {"libtorch", agent::sbert::TorchVersion()},
            {"opengl", sim::GlVersion()},
            {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                  std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                  std::to_string(NLOHMANN_JSON_VERSION_PATCH)}}}};
}

namespace {

// upper_bounds.csv, breakdown.csv and sweeps.csv (controls.h); each absent when it would be empty.
void WriteControls(const Suite& suite, const std::string& csv, const std::string& dir) {
  const std::string where = (fs::path(dir) / "episodes.csv").string();
  const std::vector<UpperBound> bounds = UpperBounds(suite, csv, where);
  const fs::path ub = fs::path(dir) / "upper_bounds.csv";
  if (bounds.empty()) {
    fs::remove(ub);
  } else {
    scenes::WriteFileAtomic(ub.string(), UpperBoundsCsv(bounds));
  }
  const CsvTable table = ParseCsvTable(csv, where);
  std::vector<BreakdownRow> rows;
  for (const auto& [a, b] : BreakdownPairs(suite)) {
    std::vector<BreakdownRow> more = Breakdown(table, a, b, suite.seed + 11);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  const fs::path bd = fs::path(dir) / "breakdown.csv";
  if (rows.empty()) {
    fs::remove(bd);
  } else {
    scenes::WriteFileAtomic(bd.string(), BreakdownCsv(rows));
  }
  const fs::path sw = fs::path(dir) / "sweeps.csv";
  const std::vector<SweepCurvePoint> curves = SweepCurves(suite, table);
  if (curves.empty()) {
    fs::remove(sw);
  } else {
    scenes::WriteFileAtomic(sw.string(), SweepsCsv(curves));
  }
}

}  // namespace

namespace {
// The columns of episodes.csv that the summary reads, by name; `last_used`:
// the highest of those every row has (rows of older builds may have fewer
// columns after them).
struct SummaryColumns {
  SummaryColumns() {
    const CsvTable columns = ParseCsvTable(std::string(kEpisodesHeader) + "\n", "episodes.csv");
    width = columns.header.size();
    c_scene = columns.Need("scene"), c_target = columns.Need("target"), c_d0 = columns.Need("d0");
    c_steps = columns.Need("steps"), c_called = columns.Need("called_stop"), c_success = columns.Need("success");
    c_spl = columns.Need("spl"), c_soft = columns.Need("soft_spl"), c_dtg = columns.Need("dtg");
    c_failure = columns.Need("failure_reason"), c_forward = columns.Need("forward_steps");
    c_look = columns.Need("look_around_steps"), c_replans = columns.Need("replans");
    c_recoveries = columns.Need("recoveries"), c_frontiers = columns.Need("frontiers_chosen");
    c_after = columns.Need("path_after_seen"), c_observed = columns.Need("observed_share");
    room = {{{"suc", columns.Need("suc")}, {"epp", columns.Need("epp")}, {"suc_no_living", columns.Need("suc_no_living")}}};
    for (int c : {c_scene, c_target, c_d0, c_steps, c_called, c_success, c_spl, c_soft, c_dtg, c_failure, c_forward, c_look,
                  c_replans, c_recoveries, c_frontiers, c_after, c_observed}) {
      last_used = std::max(last_used, c);
    }
    for (const auto& rc : room) last_used = std::max(last_used, rc.second);
    // Columns of issue 32, absent from the rows of older builds.
    c_decisions = columns.Need("decisions"), c_unlike = columns.Need("decisions_unlike_nearest");
    c_rooms_before = columns.Need("rooms_before_target");
  }
  size_t width = 0;
  int c_scene, c_target, c_d0, c_steps, c_called, c_success, c_spl, c_soft, c_dtg, c_failure, c_forward, c_look;
  int c_replans, c_recoveries, c_frontiers, c_after, c_observed, c_decisions, c_unlike, c_rooms_before;
  std::array<std::pair<const char*, int>, 3> room;
  int last_used = 0;
};

// Per bucket (a configuration, or a configuration and target): metric -> values, and the house of each
// value of the metrics with intervals (sr, spl, soft_spl, dtg: one a row).
struct Bucket {
  std::map<std::string, std::vector<double>> values;
  std::vector<std::string> houses;
};

// A row's metrics (its fields `f`, by `c`'s columns) into a bucket.
void AddToBucket(const std::vector<std::string>& f, const SummaryColumns& c, Bucket* bucket) {
  const int c_scene = c.c_scene, c_d0 = c.c_d0, c_steps = c.c_steps, c_called = c.c_called, c_success = c.c_success;
  const int c_spl = c.c_spl, c_soft = c.c_soft, c_dtg = c.c_dtg, c_forward = c.c_forward, c_look = c.c_look;
  const int c_replans = c.c_replans, c_recoveries = c.c_recoveries, c_frontiers = c.c_frontiers, c_after = c.c_after;
  const int c_observed = c.c_observed, c_decisions = c.c_decisions, c_unlike = c.c_unlike;
  const int c_rooms_before = c.c_rooms_before;
  const auto& room_columns = c.room;
  const double dtg = f[c_dtg] == "inf" ? std::stod(f[c_d0]) : std::stod(f[c_dtg]);
  auto& m = bucket->values;
  bucket->houses.push_back(f[c_scene]);
  m["sr"].push_back(std::stod(f[c_success]));
  m["spl"].push_back(std::stod(f[c_spl]));
  m["soft_spl"].push_back(std::stod(f[c_soft]));
  m["dtg"].push_back(dtg);
  const double steps = std::max(1.0, std::stod(f[c_steps]));
  m["forward_share"].push_back(std::stod(f[c_forward]) / steps);
  m["look_around_share"].push_back(std::stod(f[c_look]) / steps);
  m["replans"].push_back(std::stod(f[c_replans]));
  m["recoveries"].push_back(std::stod(f[c_recoveries]));
  m["frontiers_chosen"].push_back(std::stod(f[c_frontiers]));
  if (std::stod(f[c_after]) >= 0.0) m["path_after_seen"].push_back(std::stod(f[c_after]));
  m["observed_share"].push_back(std::stod(f[c_observed]));
  m["max_steps"].push_back(f[c_called] == "0" ? 1.0 : 0.0);
  for (auto [k, col] : room_columns) {
    if (!f[col].empty()) m[k].push_back(std::stod(f[col]));
  }
  if (!f[c_decisions].empty() && !f[c_unlike].empty() && std::stod(f[c_decisions]) > 0.0) {
    m["unlike_nearest"].push_back(std::stod(f[c_unlike]) / std::stod(f[c_decisions]));
  }
  if (!f[c_rooms_before].empty()) {
    m["rooms_before_target"].push_back(std::stod(f[c_rooms_before]));
  }
}

// The rows in suite order (episodes.csv, timing.csv, trajectories.jsonl) and
// their metrics by configuration and by configuration and target.
struct CollectedRows {
  std::string csv = std::string(kEpisodesHeader) + "\n", tcsv = std::string(kTimingHeader) + "\n", traj;
  std::map<std::string, Bucket> per_config;
  std::map<RowKey, Bucket> per_category;  // (config, target)
};

CollectedRows CollectRows(const Suite& suite, const std::vector<std::string>& episode_ids, const ResultSet& set,
                          const std::string& dir, WrittenResults* w) {
  const SummaryColumns cols;
  CollectedRows out;
  for (const SuiteConfig& cfg : suite.configs) {
    for (const std::string& id : episode_ids) {
      const RowKey key{cfg.name, id};
      auto it = set.rows.find(key);
      if (it == set.rows.end()) {
        ++w->missing;
        continue;
      }
      // Metrics back from the row, by the header's column names.
      std::vector<std::string> f = SplitCsvLine(it->second);
      if (static_cast<int>(f.size()) <= cols.last_used) {
        throw FormatError(dir + ": a row with " + std::to_string(f.size()) + " fields (at least " +
                          std::to_string(cols.last_used + 1) + " wanted): " + it->second);
      }
      // A row of an older build (resumed) lacks the columns added since: empty.
      const size_t width = cols.width;
      out.csv += it->second + (f.size() < width ? std::string(width - f.size(), ',') : std::string()) + "\n";
      if (f.size() < width) f.resize(width);
      if (auto t = set.timing.find(key); t != set.timing.end()) out.tcsv += t->second + "\n";
      if (auto t = set.trajectories.find(key); t != set.trajectories.end()) out.traj += t->second + "\n";
      ++w->rows;
      if (IsErrorReason(f[cols.c_failure])) ++w->failures;
      AddToBucket(f, cols, &out.per_config[cfg.name]);
      AddToBucket(f, cols, &out.per_category[{cfg.name, f[cols.c_target]}]);
    }
  }
  return out;
}

// summary.csv: per configuration (all targets, then each target) the means
// with intervals and the telemetry means.
std::string SummaryCsv(const Suite& suite, CollectedRows& rows) {
  std::map<std::string, Bucket>& per_config = rows.per_config;
  std::map<RowKey, Bucket>& per_category = rows.per_category;
  // Telemetry means: forward_share and look_around_share of all steps, replans,
  // recoveries and frontiers chosen per episode, path_after_seen over the
  // episodes that detected the target, observed_share of the navigable area,
  // out_of_steps: the share of episodes that never called stop; suc, epp and
  // suc_no_living over the episodes of policies with a room map (empty without);
  // unlike_nearest: the share of an episode's frontier decisions unlike
  // nearest-frontier's, over the episodes with decisions; rooms_before_target:
  // rooms entered before the target's (RoomsBeforeTarget), where known (both
  // empty for rows of builds before them).
  const char* const telemetry[] = {"forward_share", "look_around_share", "replans", "recoveries", "frontiers_chosen",
                                   "path_after_seen", "observed_share", "max_steps", "suc", "epp", "suc_no_living"};
  const char* const late_telemetry[] = {"unlike_nearest", "rooms_before_target"};
  std::string summary = "config,target,n,sr,sr_lo,sr_hi,spl,spl_lo,spl_hi,soft_spl,soft_spl_lo,soft_spl_hi,dtg,dtg_lo,dtg_hi,"
                        "forward_share,look_around_share,replans,recoveries,frontiers_chosen,path_after_seen,"
                        "observed_share,out_of_steps,suc,epp,suc_no_living,houses,privileged,unlike_nearest,"
                        "rooms_before_target\n";
  // Intervals: the bootstrap over houses (an episode's scene), the episodes of a house drawn together.
  auto add = [&](const std::string& config, const std::string& target, Bucket& bucket) {
    auto& m = bucket.values;
    summary += Field(config) + "," + target + "," + std::to_string(m["sr"].size());
    for (const char* k : {"sr", "spl", "soft_spl", "dtg"}) {
      const MeanInterval mi = ClusterBootstrapMean(m[k], bucket.houses, suite.seed + 7);
      summary += "," + Num(mi.mean) + "," + Num(mi.lo) + "," + Num(mi.hi);
    }
    for (const char* k : telemetry) {
      const std::vector<double>& v = m[k];
      double sum = 0.0;
      for (double x : v) sum += x;
      const bool room = std::string(k).rfind("suc", 0) == 0 || std::string(k) == "epp";
      summary += "," + (v.empty() ? (room ? std::string() : Num(0.0)) : Num(sum / v.size()));
    }
    summary += "," + std::to_string(std::set<std::string>(bucket.houses.begin(), bucket.houses.end()).size());
    std::string oracles;
    for (const SuiteConfig& c : suite.configs) {
      if (c.name == config) oracles = OracleText(c.oracles);
    }
    summary += "," + Field(oracles);
    for (const char* k : late_telemetry) {
      const std::vector<double>& v = m[k];
      double sum = 0.0;
      for (double x : v) sum += x;
      summary += "," + (v.empty() ? std::string() : Num(sum / v.size()));
    }
    summary += "\n";
  };
  for (const SuiteConfig& cfg : suite.configs) {
    if (per_config.count(cfg.name)) add(cfg.name, "all", per_config[cfg.name]);
    for (auto& [key, m] : per_category) {
      if (key.first == cfg.name) add(cfg.name, key.second, m);
    }
  }
  return summary;
}

// paired.csv: every configuration against the reference, on the episodes both ran.
void WritePairedCsv(const Suite& suite, const std::string& csv, const std::string& dir) {
  if (suite.configs.size() > 1) {
    const std::string reference = suite.reference.empty() ? suite.configs.front().name : suite.reference;
    const auto scores = ReadScores(csv, (fs::path(dir) / "episodes.csv").string());
    std::string paired = std::string(kPairedHeader) + ",privileged\n";  // the configuration's oracles
    const auto ref = scores.find(reference);
    for (const SuiteConfig& cfg : suite.configs) {
      const auto it = scores.find(cfg.name);
      if (cfg.name == reference || it == scores.end() || ref == scores.end()) continue;
      paired += PairedRow(ComparePaired(cfg.name, it->second, reference, ref->second, suite.seed + 11)) + "," +
                Field(OracleText(cfg.oracles)) + "\n";
    }
    scenes::WriteFileAtomic((fs::path(dir) / "paired.csv").string(), paired);
  } else {
    fs::remove(fs::path(dir) / "paired.csv");  // one configuration: nothing to pair (none left from a bigger suite)
  }
}

// decisions.csv and calibration.csv (the latter only with goals that have a chance).
void WriteDecisionsAndCalibration(const Suite& suite, const std::string& csv, const ResultSet& set,
                                  const std::string& dir) {
  std::vector<std::string> names;
  for (const SuiteConfig& c : suite.configs) names.push_back(c.name);
  const std::string reference = suite.reference.empty() ? suite.configs.front().name : suite.reference;
  const CsvTable table = ParseCsvTable(csv, (fs::path(dir) / "episodes.csv").string());
  scenes::WriteFileAtomic((fs::path(dir) / "decisions.csv").string(),
                          DecisionsCsv(table, set.trajectories, names, reference, suite.seed + 13));
  std::vector<std::pair<std::string, std::string>> marked;
  for (const SuiteConfig& c : suite.configs) marked.emplace_back(c.name, OracleText(c.oracles));
  const std::string calibration = CalibrationCsv(table, set.trajectories, marked, suite.seed + 17);
  if (calibration.find('\n') + 1 < calibration.size()) {
    scenes::WriteFileAtomic((fs::path(dir) / "calibration.csv").string(), calibration);
  } else {
    fs::remove(fs::path(dir) / "calibration.csv");  // no goal with a chance (none left from another run)
  }
}
}  // namespace

WrittenResults WriteResults(const Suite& suite, const std::vector<std::string>& episode_ids, const ResultSet& set,
                            const std::string& dir, const nlohmann::json& run_info) {
  fs::create_directories(dir);
  WrittenResults w;
  CollectedRows rows = CollectRows(suite, episode_ids, set, dir, &w);
  const std::string& csv = rows.csv;
  scenes::WriteFileAtomic((fs::path(dir) / "episodes.csv").string(), csv);
  scenes::WriteFileAtomic((fs::path(dir) / "timing.csv").string(), rows.tcsv);
  scenes::WriteFileAtomic((fs::path(dir) / "trajectories.jsonl").string(), rows.traj);
  // The failure taxonomy and the approach to the target (issue 29).
  const std::vector<ApproachSummary> approach =
      SummariseApproach(ParseCsvTable(csv, (fs::path(dir) / "episodes.csv").string()));
  scenes::WriteFileAtomic((fs::path(dir) / "failures.csv").string(), FailuresCsv(approach));
  scenes::WriteFileAtomic((fs::path(dir) / "approach.csv").string(), ApproachCsv(approach));
  scenes::WriteFileAtomic((fs::path(dir) / "summary.csv").string(), SummaryCsv(suite, rows));
  WritePairedCsv(suite, csv, dir);
  WriteControls(suite, csv, dir);
  WriteDecisionsAndCalibration(suite, csv, set, dir);
  nlohmann::json run = Provenance();
  run["suite"] = SuiteJson(suite);
  run["episodes"] = episode_ids.size();
  run["episode_ids"] = episode_ids;
  run["rows"] = w.rows;
  run["failures"] = w.failures;
  run["missing"] = w.missing;
  run.update(run_info);
  scenes::WriteFileAtomic((fs::path(dir) / "run.json").string(), run.dump(1) + "\n");
  return w;
}

MergeReport MergeResults(const Suite& suite, const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw Error("merge: no shard folders given");
  for (const std::string& dir : dirs) {
    if (fs::exists(out_dir) && fs::exists(dir) && fs::equivalent(dir, out_dir)) {
      throw Error("merge: the output folder " + out_dir + " is one of the shards; merge into another folder");
    }
  }
  const nlohmann::json want = SuiteJson(suite);
  ResultSet merged;
  std::map<std::string, nlohmann::json> settings;  // configuration -> the settings its rows were made under
  std::vector<std::string> episode_ids;
  std::vector<std::string> shards;
  nlohmann::json machines = nlohmann::json::array();  // each shard's host and machine (run.json "machine" is the merger's)
  for (const std::string& dir : dirs) {
    const std::string run_path = (fs::path(dir) / "run.json").string();
    if (!fs::exists(run_path)) throw Error(dir + ": no run.json (not a results folder of zsonbench run)");
    nlohmann::json run;
    try {
      run = nlohmann::json::parse(scenes::ReadFile(run_path));
    } catch (const nlohmann::json::exception& e) {
      throw FormatError(run_path + ": " + e.what());
    }
    nlohmann::json got = run.value("suite", nlohmann::json::object());
    for (const char* key : {"name", "dataset", "episodes", "limit", "seed", "seeds", "max_steps", "success_distance", "configs"}) {
      // "seeds": absent in the run.json of builds before it, the same as none.
      const nlohmann::json none = std::string(key) == "seeds" ? nlohmann::json::array() : nlohmann::json();
      if (got.value(key, none) != want.at(key)) {
        throw Error(run_path + ": suite." + key + " is " + got.value(key, none).dump() + ", but " +
                    suite.path + " has " + want.at(key).dump() + ": a shard of another suite");
      }
    }
    const auto ids = run.value("episode_ids", std::vector<std::string>{});
    if (episode_ids.empty()) {
      episode_ids = ids;
    } else if (ids != episode_ids) {
      throw Error(run_path + ": its episode list differs from the other shards' (another episode file?)");
    }
    shards.push_back(run.value("shard", std::string("all")));
    machines.push_back({{"shard", shards.back()}, {"host", run.value("host", std::string("?"))},
                        {"machine", run.value("machine", nlohmann::json())}});
    ResultSet one;
    ReadPartials(dir, one);
    // Every shard's rows of a configuration made under the same settings.
    for (const auto& [name, got_settings] : ReadRecordedSettings(dir)) {
      auto [it, inserted] = settings.emplace(name, got_settings);
      if (inserted) continue;
      std::string what;
      for (const std::string& c : SettingsChanges(it->second, got_settings)) what += "; " + c;
      if (!what.empty()) {
        throw Error(dir + ": configuration '" + name + "' was run under other settings than in the other shards" + what);
      }
      // The builds of the shards' rows, all of them.
      it->second[kBuildsKey] = JoinBuilds(RecordedBuilds(it->second), RecordedBuilds(got_settings));
    }
    using Lines = std::map<RowKey, std::string>;
    const std::pair<Lines*, Lines*> parts[] = {
        {&one.rows, &merged.rows}, {&one.timing, &merged.timing}, {&one.trajectories, &merged.trajectories}};
    for (const auto& pair : parts) {
      for (const auto& [key, line] : *pair.first) {
        auto [it, inserted] = pair.second->emplace(key, line);
        if (!inserted && it->second != line && pair.first == &one.rows) {
          throw Error(dir + ": the row for configuration '" + key.first + "', episode '" + key.second +
                      "' differs from another shard's: were they run from different revisions?");
        }
      }
    }
  }
  MergeReport report;
  report.out_dir = out_dir;
  report.shards = static_cast<int>(dirs.size());
  // The merged rows as partial files too, so that a run into out_dir resumes from them.
  WritePartials(out_dir, merged);
  WriteRecordedSettings(out_dir, settings);
  nlohmann::json recorded = nlohmann::json::object();
  for (const SuiteConfig& c : suite.configs) {
    if (settings.count(c.name)) recorded[c.name] = settings.at(c.name);
  }
  report.written = WriteResults(suite, episode_ids, merged, out_dir,
                                {{"merged_from", dirs}, {"shards", shards}, {"shard_machines", machines}, {"settings", recorded}});
  return report;
}

}  // namespace zsn::bench
