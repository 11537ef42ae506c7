// Frontier exploration baselines (Yamauchi 1997) as goal-selection strategies
// of the shared loop (navigation_loop.h): "frontier" goes to the frontier
// with the cheapest path (its length plus `turn_cost` per 30-degree turn needed
// to set off on it), keeping the current one unless another is cheaper by more
// than `switch_margin`; "random" picks a random frontier each time it plans
// (`keep_goal`: only when the current one is gone). Both go to the target once it is detected.
#pragma once

#include <memory>

#include "agent/policies/goal_selector.h"
#include "agent/policies/policy.h"

namespace zsn::agent {

std::unique_ptr<GoalSelector> MakeNearestFrontierSelector(double switch_margin = 6.0, double turn_cost = 0.5);
std::unique_ptr<GoalSelector> MakeRandomFrontierSelector(bool keep_goal = false);
void RegisterFrontierPolicies(class PolicyRegistry& registry);

}  // namespace zsn::agent
