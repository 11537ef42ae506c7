#include "benchmark/harness/decisions.h"

#include <nlohmann/json.hpp>

#include "benchmark/metrics/clustered.h"
#include "core/error.h"
#include "core/file_io.h"

namespace zsn::bench {
namespace {

std::string Field(const std::string& s) { return api::CsvField(s); }
std::string Num(double v) { return CsvNum(v); }

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// The poses of a trajectories.jsonl line (null when the line has none).
nlohmann::json Poses(const std::string& line) {
  try {
    const nlohmann::json j = nlohmann::json::parse(line);
    return j.value("poses", nlohmann::json());
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(std::string("trajectories.jsonl: a line that is not a trajectory: ") + e.what());
  }
}

}  // namespace

std::string DecisionsCsv(const CsvTable& episodes, const std::map<RowKey, std::string>& trajectories,
                         const std::vector<std::string>& configs, const std::string& reference, uint64_t seed) {
  const int c_config = episodes.Need("config"), c_id = episodes.Need("episode_id"), c_scene = episodes.Need("scene");
  const int c_decisions = episodes.Column("decisions"), c_unlike = episodes.Column("decisions_unlike_nearest");
  const int c_rooms = episodes.Column("rooms_before_target");
  // Per configuration: episode id -> (house, rooms before the target or -1, share unlike nearest or -1).
  struct Row {
    std::string house;
    double rooms = -1.0, unlike = -1.0;
  };
  std::map<std::string, std::map<std::string, Row>> by;
  for (const std::vector<std::string>& f : episodes.rows) {
    Row r;
    r.house = f[c_scene];
    auto present = [&](int c) { return c >= 0 && c < static_cast<int>(f.size()) && !f[c].empty(); };
    if (present(c_rooms)) r.rooms = CsvNumber(f[c_rooms], episodes.where);
    if (present(c_decisions) && present(c_unlike) && CsvNumber(f[c_decisions], episodes.where) > 0.0) {
      r.unlike = CsvNumber(f[c_unlike], episodes.where) / CsvNumber(f[c_decisions], episodes.where);
    }
    by[f[c_config]][f[c_id]] = r;
  }
  std::string out =
      "config,reference,episodes,same_trajectory,same_trajectory_share,unlike_nearest,rooms_before_target,"
      "rooms_before_target_diff,rooms_before_target_lo,rooms_before_target_hi,rooms_n\n";
  const auto ref = by.find(reference);
  for (const std::string& config : configs) {
    const auto it = by.find(config);
    if (it == by.end()) continue;
    std::vector<double> unlike, rooms, diff;
    std::vector<std::string> houses;
    int same = 0, compared = 0;  // episodes both ran with both trajectories
    for (const auto& [id, r] : it->second) {
      if (r.unlike >= 0.0) unlike.push_back(r.unlike);
      if (r.rooms >= 0.0) rooms.push_back(r.rooms);
      if (ref == by.end() || config == reference) continue;
      const auto other = ref->second.find(id);
      if (other == ref->second.end()) continue;
      const auto a = trajectories.find({config, id}), b = trajectories.find({reference, id});
      if (a != trajectories.end() && b != trajectories.end()) {
        ++compared;
        if (Poses(a->second) == Poses(b->second)) ++same;
      }
      if (r.rooms >= 0.0 && other->second.rooms >= 0.0) {
        diff.push_back(r.rooms - other->second.rooms);
        houses.push_back(r.house);
      }
    }
    out += Field(config) + "," + Field(reference) + "," + std::to_string(it->second.size()) + ",";
    const bool against = config != reference && compared > 0;
    out += (against ? std::to_string(same) + "," + Num(static_cast<double>(same) / compared) : std::string(",")) + ",";
    out += (unlike.empty() ? std::string() : Num(Mean(unlike))) + "," + (rooms.empty() ? std::string() : Num(Mean(rooms)));
    if (config != reference && !diff.empty()) {
      const MeanInterval mi = ClusterBootstrapMean(diff, houses, seed);
      out += "," + Num(mi.mean) + "," + Num(mi.lo) + "," + Num(mi.hi) + "," + std::to_string(diff.size());
    } else {
      out += ",,,,";
    }
    out += "\n";
  }
  return out;
}

}  // namespace zsn::bench
