// The one ObjectNav loop every navigation policy runs (VLFM's
// base_objectnav_policy): observe (detections, the OctoMap occupancy map, the
// object map) -> when the target is believed (enough ranged detections whose
// label holds at their spots: ObjectMap::Best), go to it and stop within
// reach; a believed target the map cannot reach yet is kept, the frontier
// toward it explored and the target tried again at every replan -> a
// detection not yet believed (a candidate) is approached to look closer and
// dropped once other labels outweigh it there or it is near and still not
// believed -> otherwise ask the GoalSelector for a frontier -> plan on the agent's map
// (one weighted grid search from the robot: agent/planning/grid_planner.h) ->
// follow the path -> replan on collisions, every few steps and when the goal
// frontier is seen or gone. A frontier whose waypoint is reached while it is
// still there is spent (it cannot be seen from there). The loop stops only
// when no frontier is left and no unexplored region larger than
// `min_unexplored_area` borders the reachable part of the map, after looking
// around up to `look_again` times.
//
// Every decision depends on the observations and the episode's seed only,
// never on time; the time spent is measured for the results only.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/perception/detector.h"
#include "agent/policies/goal_selector.h"
#include "agent/policies/policy.h"

namespace zsn::agent {

struct LoopConfig {
  double stop_distance = 0.6;      // m from the target's estimated position at which to stop
  double reach_distance = 1.0;     // m: at the planned cell near the target, stop if this near it
  double min_confidence = 1.5;     // summed detection scores before the target is believed
  double min_share = 0.5;          // of the labels at its detections' spots that named the target
  int min_detections = 3;          // detections of it at a known range before the target is believed
  double candidate_confidence = 0.5;  // a target detection this confident, not yet believed, is approached (0: never)
  int replan_every = 5;            // steps between replans on the way to a goal
  int initial_spin = 12;           // 30-degree turns in place at the start (a full look around)
  int look_again = 3;              // full looks around when nothing is left to go to, before stopping
  int face_turns = 6;              // turns at most to face a frontier whose waypoint was reached
  int min_frontier_cells = 15;     // smaller frontier segments (cells of 0.1 m) are goals only when no bigger one is left
  double keep_goal_distance = 1.0; // m: a frontier this near the goal's centroid is still the goal
  double spent_radius = 0.5;       // m: frontiers with a waypoint this near a spent one are skipped
  double min_unexplored_area = 2.0;  // m^2: a bigger unknown region next to reachable space forbids a stop
  double clearance_cost = 2.0;     // grid planner: extra step weight at the traversable edge
  double turn_penalty = 0.4;       // follower: m of cost-to-go a turn must save
  int lookahead = 3;               // follower: forward steps looked ahead on each heading
  double robot_radius = 0.18;      // m
  size_t max_planner_cells = 250000;  // work cap of one grid search
  bool explore_only = false;       // never go to the target: explore until nothing is left (EAM validation)
  // The path the robot follows to each goal: "grid" (down the grid
  // planner's cost field to the goal) or "rrt-connect" (OMPL's RRT-Connect
  // on the same traversable cells of the agent's own map, seeded by the
  // episode and step, then followed down the cost field inside a corridor
  // of corridor_width around that path; the grid field where it finds none).
  // The goals and their costs are the grid planner's either way.
  std::string planner = "grid";
  double corridor_width = 0.6;     // m: the rrt-connect path's corridor, across
};

namespace eam {
class EnvironmentalAttributesMap;
}
// Makes the episode's EAM on the episode's occupancy map (null: none).
using EamFactory = std::function<std::unique_ptr<eam::EnvironmentalAttributesMap>(const OccupancyMap&)>;

// Makes the shared loop with a strategy. `detector` null: the loop reads the
// detections the observation carries (the simulator's detector).
// With `make_eam`, the loop keeps an EAM, updated every frame after the
// occupancy map (timed as the `eam` part), handed to the selector in
// GoalContext::eam and exposed through Policy::room_map.
std::unique_ptr<Policy> MakeNavigationLoop(const LoopConfig& config, std::unique_ptr<GoalSelector> selector,
                                           std::unique_ptr<Detector> detector = nullptr, EamFactory make_eam = nullptr);

// The loop's declared parameters, with defaults, for a registry entry; and
// the config they give.
const std::vector<ParamSpec>& LoopParams();
LoopConfig LoopConfigFrom(const Params& params);

}  // namespace zsn::agent
