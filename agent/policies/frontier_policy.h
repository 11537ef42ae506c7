// Frontier exploration baselines (Yamauchi 1997) as goal-selection strategies
// of the shared loop (navigation_loop.h): "frontier" goes to the frontier
// with the cheapest path (its length plus `turn_cost` per 30-degree turn needed
// to set off on it), keeping the current one unless another is cheaper by more
// than `switch_margin`; "random" picks a random frontier each time it plans
// (`keep_goal`: only when the current one is gone). Both go to the target once it is detected.
#pragma once

#include <memory>
#include <vector>

#include "agent/policies/goal_selector.h"
#include "agent/policies/policy.h"

namespace zsn::agent {

// The nearest-frontier selector's defaults (tuned on procgen-val long episodes: docs/agents.md).
constexpr double kSwitchMargin = 6.0;  // m
constexpr double kTurnCost = 1.0;      // m per 30-degree turn to set off

std::unique_ptr<GoalSelector> MakeNearestFrontierSelector(double switch_margin = kSwitchMargin,
                                                          double turn_cost = kTurnCost);
std::unique_ptr<GoalSelector> MakeRandomFrontierSelector(bool keep_goal = false);
// The nearest-frontier strategy's flags (switch_margin, turn_cost), for eam-frontier.
const std::vector<ParamSpec>& NearestFrontierParams();

}  // namespace zsn::agent
