// The agent side of an episode: a Policy gets the task once (target category,
// sensor, a seed) and then one observation a step (with the simulator's
// detections),
// and answers with an action. It never sees the scene itself. Policies are made
// by name from a registry that lists each one's parameters with defaults, so a
// suite file picks a policy and sets its flags, and `zsonbench policies` prints
// them.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/api/taxonomy.h"
#include "sim/api/types.h"

namespace zsn::agent {

struct Task {
  api::ObjectCategory target = api::ObjectCategory::kChair;
  api::SensorSpec sensor;
  uint64_t seed = 0;
};

// Seconds a policy spent in each part since Reset.
struct PartTimes {
  double perception = 0.0;  // detection
  double mapping = 0.0;     // occupancy and object maps
  double planning = 0.0;    // frontiers, paths, following, decisions
};

// What a policy did, for the results (episodes.csv): counts over the episode.
struct PolicyStats {
  int look_around_steps = 0;        // turns in place to look (the start's spin, looks again, facing a frontier)
  int replans = 0;                  // global paths planned
  int recoveries = 0;               // stuck recoveries started by the follower
  int frontiers_chosen = 0;         // exploration goals chosen (a new frontier each)
  int target_first_seen_step = -1;  // first step a detection named the target; -1: never
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual void Reset(const Task& task, const api::Observation& first) = 0;
  virtual api::Action Act(const api::Observation& observation) = 0;
  // Why the last stop was called ("target reached", "no frontiers left"), for the results.
  virtual std::string stop_reason() const { return ""; }
  // Where the time went; a policy that does not measure its parts reports it
  // all as planning.
  virtual PartTimes part_times() const { return {}; }
  virtual PolicyStats stats() const { return {}; }
};

struct ParamSpec {
  std::string name;
  double default_value = 0.0;
  std::string help;
};

using Params = std::map<std::string, double>;

struct PolicyEntry {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Policy>(const Params&)> make;
};

class PolicyRegistry {
 public:
  // The registry with every built-in policy, filled explicitly.
  static const PolicyRegistry& Default();
  void Add(PolicyEntry entry);
  const PolicyEntry* Find(const std::string& name) const;
  const std::vector<PolicyEntry>& entries() const { return entries_; }
  // Makes a policy; unknown names and unknown parameters are errors naming them.
  std::unique_ptr<Policy> Make(const std::string& name, const Params& params) const;

 private:
  std::vector<PolicyEntry> entries_;
};

// The value of a declared parameter: the given one or its default.
double Param(const Params& given, const std::vector<ParamSpec>& specs, const std::string& name);

}  // namespace zsn::agent
