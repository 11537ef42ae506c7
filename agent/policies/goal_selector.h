// Goal selection: the one part in which ObjectNav strategies differ. The
// shared loop (agent/policies/navigation_loop.h) observes, maps, finds the
// frontiers reachable on the agent's map with their path costs, and asks a
// GoalSelector which one to explore next; it then plans, follows, recognises
// the target and stops. Nearest frontier, random frontier, ESC-style scoring
// and MHR are each one GoalSelector. Every input is the agent's own belief
// (map, frontiers, object hypotheses); nothing comes from the scene.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "agent/mapping/frontiers.h"
#include "agent/mapping/object_map.h"
#include "agent/mapping/occupancy_map.h"
#include "agent/policies/policy.h"
#include "core/rng.h"
#include "core/taxonomy.h"
#include "sim/api/types.h"

namespace zsn::agent {

namespace eam {
class EnvironmentalAttributesMap;
}

struct GoalContext {
  api::ObjectCategory target = api::ObjectCategory::kChair;
  api::Pose pose;
  int step = 0;
  const MapFrame* map = nullptr;                 // the agent's map (possibly cropped to what is known)
  const std::vector<Frontier>* frontiers = nullptr;  // candidates: reachable, not spent; cheapest path first
  std::optional<size_t> current;                 // the frontier now being explored, if still a candidate
  const ObjectMap* objects = nullptr;
  Rng* rng = nullptr;                            // the episode's seeded generator
  const eam::EnvironmentalAttributesMap* eam = nullptr;  // the agent's EAM, when the policy keeps one
  // Path lengths (m) on the agent's map from `from` to each of `to` (+inf:
  // not reachable); points off the traversable cells (an object, a frontier's
  // centroid) are taken at the nearest traversable cell within 1.2 m. Each
  // call from a point other than the robot is one more grid search.
  std::function<std::vector<double>(const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& to)> path_lengths;
};

class GoalSelector {
 public:
  virtual ~GoalSelector() = default;
  // A new episode: its target and seed (for strategies with randomness).
  virtual void Reset(api::ObjectCategory /*target*/, uint64_t /*seed*/) {}
  // Asked first at every plan: a point to search near instead of a frontier
  // (MHR's object level: beside a detected object in a likely room); the loop
  // goes to the reachable cell nearest it, faces it, then calls PointDone.
  virtual std::optional<Eigen::Vector2d> SearchPoint(const GoalContext& /*context*/) { return std::nullopt; }
  // The point was reached and faced (`reached`), or cannot be reached on the map.
  virtual void PointDone(const Eigen::Vector2d& /*point*/, bool /*reached*/) {}
  // The index of the frontier to explore next; nullopt: none is worth it (the
  // loop then looks around or stops).
  virtual std::optional<size_t> Choose(const GoalContext& context) = 0;
  // The chance the strategy gave the goal it last returned (Choose or
  // SearchPoint) that the target is found there, in [0, 1]; < 0: it gives
  // none (telemetry only: the harness's calibration of these chances).
  virtual double last_chance() const { return -1.0; }
  // What the strategy's reasoner did since Reset (none: zero).
  virtual ReasoningStats reasoning() const { return {}; }
};

// Scripted fake for tests: calls a function.
class ScriptedSelector final : public GoalSelector {
 public:
  using Script = std::function<std::optional<size_t>(const GoalContext&)>;
  explicit ScriptedSelector(Script script) : script_(std::move(script)) {}
  std::optional<size_t> Choose(const GoalContext& c) override { return script_(c); }

 private:
  Script script_;
};

}  // namespace zsn::agent
