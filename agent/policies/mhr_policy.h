// The paper's decision module as a goal strategy: MLLM Hierarchical Reasoning
// (Algorithm 2) over the Environmental Attributes Map, policy "eam-mhr".
// While the target is not believed seen (the shared loop goes to it once it
// is):
//   commonsense level  once an episode: which room types hold the target
//                      (E_Q: the likeliest types up to `likely_mass`);
//   environment level  on events (the first goal of the tour reached or
//                      vanished, a new room type under the robot, every
//                      `reason_every` steps): rank the frontiers by what lies
//                      behind each (the unknown region it opens onto and the
//                      EAM's belief there, observed or predicted:
//                      agent/eam/beyond.h), their path and turns, keep the
//                      best `frontier_picks`;
//   object level       when the robot stands in a room of a type in E_Q: rank
//                      the objects detected in it, keep the best `object_picks`
//                      with a score of at least `min_object_score`;
//   tour               order the kept frontiers and object points from the
//                      robot by the least expected path to the target: each
//                      leg weighed by the chance the target was not found at
//                      the stops before it (the reply's chances, never its
//                      scores; none: 0; with chances near 0 the shortest open tour,
//                      agent/planning/tsp.h), on path lengths of the agent's
//                      map, and follow it: each stop a goal of the loop.
// Every answer comes from a Reasoner (agent/reasoning) chosen by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/policies/goal_selector.h"
#include "agent/policies/policy.h"
#include "agent/reasoning/reasoner.h"

namespace zsn::agent {

struct MhrConfig {
  int reason_every = 40;          // steps between environment-level decisions without another event
  int max_candidates = 10;        // frontiers (cheapest first) shown to the reasoner
  int frontier_picks = 4;         // frontiers kept from its ranking (2 before issue 32: the tour then seldom mattered)
  double keep_score = 0.2;        // ... each with at least this share of the best score
  double switch_ratio = 1.5;      // the frontier followed stays first unless another scores this many times as much
  int object_picks = 2;           // object points kept
  double min_object_score = 0.2;  // the least score of a kept object (embedded: its lift over the target's base rate)
  double object_radius = 6.0;     // m of path: detected objects this near the robot are object-level candidates
  double min_object_confidence = 1.0;  // summed detection scores of an object candidate
  double likely_mass = 0.8;       // E_Q: the likeliest room types up to this probability
  int max_likely = 3;             // ... and at most this many
  double room_confidence = 0.4;   // the EAM's type under the robot counts when this probable
  double near_distance = 2.0;     // m: objects this near a frontier are listed with it
  double beyond_depth = 6.0;      // m into the unknown: the region behind a frontier (agent/eam/beyond.h)
  double context_depth = 1.0;     // m: unbelieved cells this near a frontier continue its seen room
  double turn_cost = 1.0;         // m a 30-degree turn to set off toward a frontier is worth (frontier's kTurnCost)
  std::string picture_dir;        // when set: every EAM / object picture is also written there (PNG)
  bool tsp = true;                // false: the chosen points in order of path length from the robot (no tour)
  bool text_only = false;         // the LLM ablation: only the environment level, asked as text (kChooseText:
                                  // each frontier's path length and the objects seen near it; no room vectors,
                                  // no pictures, no commonsense or object level)
};

// A GoalSelector asking `reasoner` (owned) the paper's three questions.
std::unique_ptr<GoalSelector> MakeMhrSelector(const MhrConfig& config, std::unique_ptr<reasoning::Reasoner> reasoner);


}  // namespace zsn::agent
