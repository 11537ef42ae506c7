#include "agent/policies/frontier_policy.h"

#include <cmath>

#include "agent/policies/navigation_loop.h"

namespace zsn::agent {
namespace {

class NearestFrontier final : public GoalSelector {
 public:
  NearestFrontier(double switch_margin, double turn_cost) : margin_(switch_margin), turn_cost_(turn_cost) {}
  std::optional<size_t> Choose(const GoalContext& c) override {
    // Candidates come cheapest first; the current goal gets a head start.
    std::optional<size_t> best;
    double best_cost = 0.0;
    for (size_t i = 0; i < c.frontiers->size(); ++i) {
      const Frontier& f = (*c.frontiers)[i];
      // Path cost, plus the turns to set off on it, less the current goal's head start.
      const double cost = f.path_length + turn_cost_ * std::abs(f.initial_turn) / (M_PI / 6) - (c.current == i ? margin_ : 0.0);
      if (!best || cost < best_cost) {
        best = i;
        best_cost = cost;
      }
    }
    return best;
  }

 private:
  double margin_, turn_cost_;
};

// A random frontier each time the loop plans (every replan_every steps and
// at each goal), or, with `keep`, only when the current one is gone.
class RandomFrontier final : public GoalSelector {
 public:
  explicit RandomFrontier(bool keep) : keep_(keep) {}
  std::optional<size_t> Choose(const GoalContext& c) override {
    if (c.frontiers->empty()) return std::nullopt;
    if (keep_ && c.current) return c.current;
    return static_cast<size_t>(c.rng->Int(0, static_cast<int>(c.frontiers->size()) - 1));
  }

 private:
  bool keep_;
};

std::vector<ParamSpec> NearestParams() {
  std::vector<ParamSpec> p = LoopParams();
  p.push_back({"switch_margin", kSwitchMargin, "m: another frontier must be this much cheaper to replace the current one"});
  p.push_back({"turn_cost", kTurnCost, "m added per 30-degree turn needed to set off toward a frontier"});
  return p;
}

std::vector<ParamSpec> RandomParams() {
  std::vector<ParamSpec> p = LoopParams();
  p.push_back({"keep_goal", 0, "1: keep the current frontier while it lasts; 0: a new random one at every plan"});
  return p;
}

}  // namespace

std::unique_ptr<GoalSelector> MakeNearestFrontierSelector(double switch_margin, double turn_cost) {
  return std::make_unique<NearestFrontier>(switch_margin, turn_cost);
}
std::unique_ptr<GoalSelector> MakeRandomFrontierSelector(bool keep_goal) {
  return std::make_unique<RandomFrontier>(keep_goal);
}

void RegisterFrontierPolicies(PolicyRegistry& registry) {
  registry.Add({"frontier", "nearest frontier by path cost (Yamauchi 1997); go to the target once detected",
                NearestParams(), [](const Params& p) {
                  return MakeNavigationLoop(LoopConfigFrom(p),
                                            MakeNearestFrontierSelector(Param(p, NearestParams(), "switch_margin"),
                                                                        Param(p, NearestParams(), "turn_cost")));
                }});
  registry.Add({"random", "a random frontier each time it plans; go to the target once detected", RandomParams(),
                [](const Params& p) {
                  return MakeNavigationLoop(LoopConfigFrom(p),
                                            MakeRandomFrontierSelector(Param(p, RandomParams(), "keep_goal") != 0.0));
                }});
}

}  // namespace zsn::agent
