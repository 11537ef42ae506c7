// Goal-selection strategies by name. A strategy (a GoalSelector with its
// flags) is a policy: the shared loop (navigation_loop.h) with it, under the
// strategy's name, with the loop's flags, the EAM's when the strategy keeps
// one (eam_policy.h) and its own. Each built-in strategy is registered from
// its own file by a zsn_part(strategy ...) line in this folder's
// CMakeLists.txt; a test adds its own with AddStrategy.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/policies/goal_selector.h"
#include "agent/policies/policy.h"

namespace zsn::agent {

struct StrategyEntry {
  std::string name;
  std::string summary;
  bool keeps_eam = false;            // the loop keeps an EAM for it (GoalContext::eam; its flags: EamParams)
  std::vector<ParamSpec> params;     // its own flags, declared once (ParamTable)
  Params eam_defaults;               // EAM flags whose defaults differ for it (eam-mhr's call gap, window and kept beliefs)
  // Makes the selector from the policy's flags (every declared one present).
  std::function<std::unique_ptr<GoalSelector>(const Params&)> make;
};
using StrategyRegistry = api::NamedRegistry<StrategyEntry>;

// The registry: the strategies of the zsn_part(strategy ...) lines, and any
// added since.
StrategyRegistry& Strategies();
// Written by the build from the zsn_part(strategy ...) lines.
void RegisterBuiltinStrategies(StrategyRegistry& registry);

// The policy of a strategy: its flags (the loop's, the EAM's with the
// strategy's defaults, its own) and the loop made with it.
PolicyEntry LoopPolicy(const StrategyEntry& strategy);
// Adds a strategy to Strategies() and its policy to PolicyRegistry::Default().
void AddStrategy(StrategyEntry strategy);

}  // namespace zsn::agent
