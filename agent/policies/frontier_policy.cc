#include "agent/policies/frontier_policy.h"

#include <cmath>

#include "agent/policies/strategies.h"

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

struct NearestConfig {
  double switch_margin = kSwitchMargin;
  double turn_cost = kTurnCost;
};
struct RandomConfig {
  bool keep_goal = false;
};

const ParamTable<NearestConfig>& NearestTable() {
  static const ParamTable<NearestConfig> t = [] {
    ParamTable<NearestConfig> t;
    t.Add("switch_margin", &NearestConfig::switch_margin,
          "m: another frontier must be this much cheaper to replace the current one")
        .Add("turn_cost", &NearestConfig::turn_cost, "m added per 30-degree turn needed to set off toward a frontier");
    return t;
  }();
  return t;
}

}  // namespace

std::unique_ptr<GoalSelector> MakeNearestFrontierSelector(double switch_margin, double turn_cost) {
  return std::make_unique<NearestFrontier>(switch_margin, turn_cost);
}
std::unique_ptr<GoalSelector> MakeRandomFrontierSelector(bool keep_goal) {
  return std::make_unique<RandomFrontier>(keep_goal);
}

const std::vector<ParamSpec>& NearestFrontierParams() {
  static const std::vector<ParamSpec> p = NearestTable().Specs();
  return p;
}

// The strategies "frontier" and "random" (zsn_part in CMakeLists.txt).
void RegisterFrontierStrategies(StrategyRegistry& registry) {
  registry.Add({"frontier", "nearest frontier by path cost (Yamauchi 1997); go to the target once detected", false,
                NearestFrontierParams(), {}, [](const Params& p) {
                  const NearestConfig c = NearestTable().Bind(p);
                  return MakeNearestFrontierSelector(c.switch_margin, c.turn_cost);
                }});
  static const ParamTable<RandomConfig> random_table = [] {
    ParamTable<RandomConfig> t;
    t.Add("keep_goal", &RandomConfig::keep_goal,
          "1: keep the current frontier while it lasts; 0: a new random one at every plan");
    return t;
  }();
  registry.Add({"random", "a random frontier each time it plans; go to the target once detected", false,
                random_table.Specs(), {},
                [](const Params& p) { return MakeRandomFrontierSelector(random_table.Bind(p).keep_goal); }});
}

}  // namespace zsn::agent
