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
#include <type_traits>
#include <vector>

#include "agent/api/room_type_map.h"
#include "core/params.h"
#include "core/registry.h"
#include "core/taxonomy.h"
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
  double eam = 0.0;         // the Environmental Attributes Map (its classifier and inpainter included)
  double reasoning = 0.0;   // the goal strategy's reasoner (MHR: prompts, pictures, answers, the TSP)
};

// What a policy's reasoner did in an episode (MHR): calls per question asked,
// failed replies (timeouts, HTTP errors, malformed), answers given by the
// fallback, replies from a response cache, tokens the endpoint reported.
struct ReasoningStats {
  bool active = false;  // the policy has a reasoner (its columns in episodes.csv are filled)
  int calls = 0;
  int failures = 0;
  int fallbacks = 0;
  int cache_hits = 0;
  long tokens = 0;
  double seconds = 0.0;  // for timing reports only, never in rows
};

// A target the agent came to believe: where, and the step it set off for it.
struct TargetBelief {
  int step = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};
constexpr size_t kMaxBeliefs = 64;

// A new exploration goal (a frontier, a search point, an unexplored region):
// the step it was chosen and, for a frontier, the chance the strategy gave it
// that the target is found there (GoalSelector::last_chance; < 0: none, and
// always none for search points and regions).
struct GoalChoice {
  int step = 0;
  double chance = -1.0;
};
constexpr size_t kMaxGoalChoices = 512;

// What a policy did, for the results (episodes.csv): counts over the episode.
struct PolicyStats {
  int look_around_steps = 0;        // turns in place to look (the start's spin, looks again, facing a frontier)
  int replans = 0;                  // global paths planned
  int recoveries = 0;               // stuck recoveries started by the follower
  int frontiers_chosen = 0;         // exploration goals chosen (a new frontier each)
  std::vector<GoalChoice> goals;    // each of them, in step order (the first kMaxGoalChoices)
  int target_first_seen_step = -1;  // first step a detection named the target; -1: never
  // The goal strategy's frontier choices among two or more candidates, and
  // how many of them differ from what nearest-frontier (frontier's rule, with
  // its turn cost and switch margin) would have chosen there.
  int decisions = 0, decisions_unlike_nearest = 0;
  // The agent's beliefs about the target (its own, from its detections; the
  // harness judges them against the ground truth): each target it came to
  // believe and set off for, with the step; where it believed the target was
  // when it stopped at it; the one it was going to when the episode ended.
  std::vector<TargetBelief> beliefs;  // in step order, at most kMaxBeliefs
  bool stopped_at_target = false;     // the last stop was "target reached", at stop_target
  Eigen::Vector2d stop_target = Eigen::Vector2d::Zero();
  bool approaching_at_end = false;    // going to a believed target when the episode ended, at end_target
  Eigen::Vector2d end_target = Eigen::Vector2d::Zero();
  // Detections of the target the agent stopped going to, by why: looked at
  // closely and not believed; no way near it on its map; lost (no longer the
  // target it believed).
  int dropped_not_believed = 0, dropped_unreachable = 0, dropped_lost = 0;
  int dropped_candidate_steps = 0;  // steps spent going to candidates then dropped (what false detections cost)
  int sampled_paths = 0, sampled_path_failures = 0;  // planner = "rrt-connect": its paths, and the plans it found none for
  int eam_predictions = 0;          // inpainter calls of the EAM
  double eam_predict_seconds = 0.0; // their time (for timing reports only, never in rows)
  ReasoningStats reasoning;
};

// Ground truth for the privileged configurations only (the oracle rows of
// benchmark/harness/oracles.h: upper bounds, marked `privileged` in every
// results file and table). The harness builds it from the scene and hands it
// to the policy through Policy::Grant before Reset; no policy parameter turns
// it on, so an ordinary configuration never gets one, and nothing in an
// Observation carries it.
struct Privileged {
  enum class Rooms {
    kNone,  // no room ground truth
    kSeen,  // the true room type on the cells the agent has observed, nothing predicted
    kAll,   // the true room type on every cell of the house, seen or not
    kUnseen,  // the true room type on the cells not observed (a perfect inpainter); the observed keep the agent's
  };
  Rooms rooms = Rooms::kNone;
  // The true room type (api::RoomType) at a plan point; -1 outside every room.
  std::function<int(const Eigen::Vector2d&)> room_at;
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
  // A policy that keeps a room-type map (an EAM) exposes it, for the harness
  // to score SUC and EPP and to draw; others return false.
  virtual bool room_map(RoomTypeMap* /*out*/) const { return false; }
  // The same with the unseen cells predicted now (an inpainter call on a copy
  // of the map, so the agent's own map and its later steps are untouched):
  // for the harness to score the prediction at fixed observed shares
  // (`zsonbench eval eam`). A map without a predictor gives room_map's.
  virtual bool room_map_predicted_now(RoomTypeMap* out) const { return room_map(out); }
  // Privileged configurations only (see Privileged): whether the policy can
  // use this ground truth (false: it has nothing to put it in, e.g. no room
  // map); kept for every episode from the next Reset on.
  virtual bool Grant(const Privileged& /*truth*/) { return false; }
};

// Parameters (core/params.h): declared once per part, listed by
// `zsonbench policies`, recorded in configs.json.
using api::Param;
using api::Params;
using api::ParamSpec;
using api::ParamTable;
using api::ParamValue;
using api::TextParam;

struct PolicyEntry {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;
  // Makes the policy from the flags' values: every declared one, the given
  // value or its default (PolicyRegistry::Make resolves them).
  std::function<std::unique_ptr<Policy>(const Params&)> make;
};

// Policies by name. Default() holds the policies of agent/policies'
// zsn_part(policy ...) lines and one per goal strategy (a strategy is a
// policy: the shared loop with it, agent/policies/strategies.h), registered
// the first time it is used; a test adds its own with Add. A policy's flags
// are listed when it is added: add reasoner backends and room classifiers
// before the first use of Default().
class PolicyRegistry {
 public:
  static PolicyRegistry& Default();
  PolicyRegistry() : entries_("policy") {}
  void Add(PolicyEntry entry) { entries_.Add(std::move(entry)); }
  void Remove(const std::string& name) { entries_.Remove(name); }
  const PolicyEntry* Find(const std::string& name) const { return entries_.Find(name); }
  // In name order.
  std::vector<const PolicyEntry*> entries() const { return entries_.entries(); }
  // Makes a policy; unknown names and unknown parameters are errors naming them.
  std::unique_ptr<Policy> Make(const std::string& name, const Params& params) const;

 private:
  api::NamedRegistry<PolicyEntry> entries_;
};
// Written by the build from the zsn_part(policy ...) lines.
void RegisterBuiltinPolicies(PolicyRegistry& registry);

}  // namespace zsn::agent
