// A benchmark suite (TOML): which episodes, the limits, the seed, and a table of
// configurations, one row per configuration and one column per flag (the policy
// and its parameters). Unknown keys are errors naming the file and key.
//
//   [suite]   name, dataset (a data set name in the cache or a folder),
//             episodes (file in the data set folder, default episodes.jsonl.gz),
//             limit (0 = all), seed, seeds (a list: every episode runs once
//             under each, its rows' ids "<id>@s<seed>"; summaries pool the
//             seeds of a house), max_steps (500), success_distance (0.1),
//             detector_recall (0.95), detector_false_positives (0.02),
//             detector_confusion (0.05): the simulated semantic sensor,
//             detector (a preset name: default, open-vocabulary, ideal;
//             the detector_* numbers then change the preset's),
//             reference (the configuration paired.csv compares the others
//             with; default the first), configs (another suite file, relative
//             to this one's folder, whose [[config]] rows this suite runs:
//             the same configurations on other episodes)
//   [[config]] name, policy, and [config.params] NAME = number or "text";
//             its own max_steps, detector (a preset) and detector_* numbers
//             where it differs from the suite; oracle = "NAME" or a list:
//             the ground truth it is given (oracles.h: rooms, seen-rooms,
//             unseen-rooms, detector), which makes it privileged (an upper bound, marked in
//             every file and table); bounds = the configuration it is the
//             upper bound of (default: the first unprivileged one with the same
//             policy and parameters)
//   [[sweep]]  param (a policy parameter of the swept configurations,
//             max_steps, detector, detector_recall, detector_false_positives,
//             detector_confusion, or house_rooms), values (a list),
//             configs (the configurations swept; default every unprivileged
//             one): one configuration per configuration and value, named
//             "CONFIG@PARAM=VALUE"; a value the configuration already has is
//             the configuration itself. A house_rooms sweep (values "A-B",
//             "A-" or N: houses with that many rooms) runs nothing: its
//             points are the swept configurations' rows in those houses.
//             A suite taking another file's configurations (`configs`)
//             expands that file's sweeps against its own settings.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/policies/policy.h"
#include "sim/perception/instance_detector.h"

namespace zsn::bench {

struct SuiteConfig {
  std::string name;
  std::string policy;
  agent::Params params;
  // Its own settings where it differs from the suite (empty: the suite's);
  // MaxSteps and Detector below give the ones in force.
  std::optional<int> max_steps;
  std::string detector_preset;
  std::map<std::string, double> detector_numbers;  // "detector_recall" etc. -> value
  // Privileged: the ground truth it is given (oracles.h), sorted; and the
  // configuration it bounds.
  std::vector<std::string> oracles;
  std::string bounds;
  std::string swept_from;  // made by a [[sweep]] of this configuration (empty: a row of the table)
  bool privileged() const { return !oracles.empty(); }
};

// One point of a sweep: the swept configuration, the value, and the
// configuration whose rows give the point (a house_rooms point: the swept
// configuration's rows in those houses).
struct SweepPoint {
  std::string base, value, config;
};

struct Sweep {
  std::string param;
  std::vector<std::string> values;  // as written ("0.1", "ideal", "5-6")
  std::vector<std::string> bases;   // the configurations swept
  bool houses = false;              // a house_rooms sweep (a filter of the rows, nothing run)
  std::vector<SweepPoint> points;   // base by base, value by value
};

struct Suite {
  std::string path;
  std::string name;
  std::string dataset;
  std::string episodes = "episodes.jsonl.gz";
  int limit = 0;
  uint64_t seed = 0;
  std::vector<uint64_t> seeds;  // empty: each episode once, under `seed`
  int max_steps = 500;
  double success_distance = 0.1;
  sim::InstanceDetectorConfig detector;
  std::string reference;  // a configuration's name; empty: the first
  std::vector<SuiteConfig> configs;  // the sweeps' configurations after the table's own
  std::vector<Sweep> sweeps;
};

// The settings in force for a configuration of the suite.
int MaxSteps(const Suite& suite, const SuiteConfig& config);
sim::InstanceDetectorConfig Detector(const Suite& suite, const SuiteConfig& config);
// The detector's settings as configs.json and run.json record them, and back.
nlohmann::json DetectorJson(const sim::InstanceDetectorConfig& detector);
sim::InstanceDetectorConfig DetectorFromJson(const nlohmann::json& j);
// The configuration a privileged one bounds: its `bounds`; for one made by a
// sweep, the same sweep point of what its base bounds; else the first
// unprivileged one with the same policy, parameters and max_steps (and
// detector, unless the oracle is the detector). Empty when none.
std::string BoundOf(const Suite& suite, const SuiteConfig& config);
// Rooms of a house within a house_rooms value ("5-6", "7-", "4").
bool HouseRoomsMatch(const std::string& value, int rooms);

// Parses and checks the suite: unknown keys, unknown policies and their
// parameters are errors before any work starts.
Suite ReadSuite(const std::string& path);
// The same from a file's text (`path` names it in errors).
Suite ParseSuite(const std::string& text, const std::string& path);

}  // namespace zsn::bench
