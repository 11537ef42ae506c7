#include "agent/policies/strategies.h"

#include "agent/policies/eam_policy.h"
#include "agent/policies/navigation_loop.h"
#include "core/error.h"

namespace zsn::agent {

StrategyRegistry& Strategies() {
  static StrategyRegistry registry = [] {
    StrategyRegistry r("goal strategy");
    RegisterBuiltinStrategies(r);
    return r;
  }();
  return registry;
}

PolicyEntry LoopPolicy(const StrategyEntry& s) {
  std::vector<ParamSpec> specs = LoopParams();
  if (s.keeps_eam) {
    std::vector<ParamSpec> eam = EamParams();
    for (ParamSpec& p : eam) {
      if (auto it = s.eam_defaults.find(p.name); it != s.eam_defaults.end()) p.default_value = it->second;
    }
    specs = api::MergeSpecs(std::move(specs), eam, "the EAM");
  }
  specs = api::MergeSpecs(std::move(specs), s.params, "the goal strategy " + s.name);
  PolicyEntry e;
  e.name = s.name;
  e.summary = s.summary;
  e.params = specs;
  e.make = [keeps_eam = s.keeps_eam, make = s.make](const Params& p) {
    return MakeNavigationLoop(LoopConfigFrom(p), make(p), nullptr, keeps_eam ? EamFactoryFrom(p) : nullptr);
  };
  return e;
}

void AddStrategy(StrategyEntry strategy) {
  PolicyRegistry& policies = PolicyRegistry::Default();  // made first: it lists the strategies already there
  if (policies.Find(strategy.name)) throw Error("a second policy named \"" + strategy.name + "\"");
  const PolicyEntry entry = LoopPolicy(strategy);
  Strategies().Add(std::move(strategy));
  policies.Add(entry);
}

}  // namespace zsn::agent
