// Frontier exploration baselines (Yamauchi 1997): map what is seen, go to a
// frontier — the nearest by path length ("frontier") or a random one
// ("random") — and once the target category is detected, go to it and stop
// when within reach. Both share this pipeline: the instance detector, the
// OctoMap-backed occupancy map, frontiers, the object map, the OMPL planner
// and the path follower.
#pragma once

#include <memory>

#include "agent/policies/policy.h"

namespace zsn::agent {

enum class FrontierChoice { kNearest, kRandom };

struct FrontierPolicyConfig {
  FrontierChoice choice = FrontierChoice::kNearest;
  double stop_distance = 0.6;       // m from the detected object's estimated position
  double min_confidence = 1.5;      // summed detection scores before a target is believed
  double min_share = 0.5;           // of the detections around it that named the target
  int replan_every = 10;            // steps
  double detector_recall = 0.95;
  double detector_false_positives = 0.02;
  double detector_confusion = 0.05;
  int initial_spin = 12;            // turns in place at the start (a full look around)
};

std::unique_ptr<Policy> MakeFrontierPolicy(const FrontierPolicyConfig& config);
void RegisterFrontierPolicies(class PolicyRegistry& registry);

}  // namespace zsn::agent
