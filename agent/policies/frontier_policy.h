// Frontier exploration baselines (Yamauchi 1997) as goal-selection strategies
// of the shared loop (navigation_loop.h): "frontier" goes to the frontier
// with the cheapest path, keeping the current one unless another is cheaper by
// more than `switch_margin`; "random" picks a random frontier whenever it needs
// a new one. Both go to the target once it is detected.
#pragma once

#include <memory>

#include "agent/policies/goal_selector.h"
#include "agent/policies/policy.h"

namespace zsn::agent {

std::unique_ptr<GoalSelector> MakeNearestFrontierSelector(double switch_margin = 1.0);
std::unique_ptr<GoalSelector> MakeRandomFrontierSelector();
void RegisterFrontierPolicies(class PolicyRegistry& registry);

}  // namespace zsn::agent
