#include "benchmark/harness/calibration.h"

#include <nlohmann/json.hpp>

#include "benchmark/metrics/clustered.h"
#include "core/error.h"
#include "core/file_io.h"

namespace zsn::bench {
namespace {

struct Goal {
  double chance = 0.0;
  int led = 0;
  std::string house;
};

// The goals of a trajectories.jsonl line with a known outcome.
std::vector<Goal> Goals(const std::string& line, const std::string& house) {
  std::vector<Goal> out;
  if (line.find("\"goals\"") == std::string::npos) return out;  // no goals: the poses need not be parsed
  try {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (!j.contains("goals")) return out;
    for (const nlohmann::json& g : j.at("goals")) {
      const double chance = g.at(1).get<double>();
      const int led = g.at(2).get<int>();
      if (!(chance >= 0.0 && chance <= 1.0) || led < -1 || led > 1) {
        throw FormatError("trajectories.jsonl: a goal [step, chance, led] out of range: " + g.dump());
      }
      if (led >= 0) out.push_back({chance, led, house});
    }
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(std::string("trajectories.jsonl: a line whose goals do not read: ") + e.what());
  }
  return out;
}

std::string Row(const std::string& config, const std::string& privileged, double lo, double hi,
                const std::vector<Goal>& goals, uint64_t seed) {
  std::vector<double> led;
  std::vector<std::string> houses;
  double chance = 0.0, brier = 0.0;
  for (const Goal& g : goals) {
    led.push_back(g.led);
    houses.push_back(g.house);
    chance += g.chance;
    brier += (g.chance - g.led) * (g.chance - g.led);
  }
  std::string out = api::CsvField(config) + "," + api::CsvField(privileged) + "," + CsvNum(lo) + "," + CsvNum(hi) + "," +
                    std::to_string(goals.size()) + ",";
  if (goals.empty()) return out + ",,,,\n";
  const double n = static_cast<double>(goals.size());
  const MeanInterval mi = ClusterBootstrapMean(led, houses, seed);
  return out + CsvNum(chance / n) + "," + CsvNum(mi.mean) + "," + CsvNum(mi.lo) + "," + CsvNum(mi.hi) + "," +
         CsvNum(brier / n) + "\n";
}

}  // namespace

const std::vector<double>& CalibrationBins() {
  static const std::vector<double> bins = {0.05, 0.1, 0.2, 0.3, 0.5, 1.0};
  return bins;
}

std::string CalibrationCsv(const CsvTable& episodes, const std::map<RowKey, std::string>& trajectories,
                           const std::vector<std::pair<std::string, std::string>>& configs, uint64_t seed) {
  const int c_config = episodes.Need("config"), c_id = episodes.Need("episode_id"), c_scene = episodes.Need("scene");
  std::map<std::string, std::vector<Goal>> by;
  for (const std::vector<std::string>& f : episodes.rows) {
    const auto t = trajectories.find({f[c_config], f[c_id]});
    if (t == trajectories.end()) continue;
    for (Goal& g : Goals(t->second, f[c_scene])) by[f[c_config]].push_back(std::move(g));
  }
  std::string out = "config,privileged,chance_lo,chance_hi,goals,mean_chance,led_share,led_lo,led_hi,brier\n";
  for (const auto& [config, privileged] : configs) {
    const auto it = by.find(config);
    if (it == by.end()) continue;
    out += Row(config, privileged, 0.0, 1.0, it->second, seed);
    double lo = 0.0;
    for (double hi : CalibrationBins()) {
      std::vector<Goal> in;
      for (const Goal& g : it->second) {
        if (g.chance >= lo && (g.chance < hi || hi >= 1.0)) in.push_back(g);
      }
      out += Row(config, privileged, lo, hi, in, seed);
      lo = hi;
    }
  }
  return out;
}

}  // namespace zsn::bench
