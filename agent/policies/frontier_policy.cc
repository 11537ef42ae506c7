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

class RandomFrontier final : public GoalSelector {
 public:
  std::optional<size_t> Choose(const GoalContext& c) override {
    if (c.frontiers->empty()) return std::nullopt;
    if (c.current) return c.current;
    return static_cast<size_t>(c.rng->Int(0, static_cast<int>(c.frontiers->size()) - 1));
  }
};

std::vector<ParamSpec> NearestParams() {
  std::vector<ParamSpec> p = LoopParams();
  p.push_back({"switch_margin", 3.0, "m: another frontier must be this much cheaper to replace the current one"});
  p.push_back({"turn_cost", 0.25, "m added per 30-degree turn needed to set off toward a frontier"});
  return p;
}

}  // namespace

std::unique_ptr<GoalSelector> MakeNearestFrontierSelector(double switch_margin, double turn_cost) {
  return std::make_unique<NearestFrontier>(switch_margin, turn_cost);
}
std::unique_ptr<GoalSelector> MakeRandomFrontierSelector() { return std::make_unique<RandomFrontier>(); }

void RegisterFrontierPolicies(PolicyRegistry& registry) {
  registry.Add({"frontier", "nearest frontier by path cost (Yamauchi 1997); go to the target once detected",
                NearestParams(), [](const Params& p) {
                  return MakeNavigationLoop(LoopConfigFrom(p),
                                            MakeNearestFrontierSelector(Param(p, NearestParams(), "switch_margin"),
                                                                        Param(p, NearestParams(), "turn_cost")));
                }});
  registry.Add({"random", "a random frontier each time a new goal is needed; go to the target once detected",
                LoopParams(),
                [](const Params& p) { return MakeNavigationLoop(LoopConfigFrom(p), MakeRandomFrontierSelector()); }});
}

}  // namespace zsn::agent
