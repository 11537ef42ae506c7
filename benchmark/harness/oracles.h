// The privileged configurations (issue 30: positive controls). An oracle is
// ground truth that a configuration is given on purpose, to show what a
// perfect part would gain: an upper bound, never an agent. A suite names them
// per configuration (`oracle = "rooms"`); the harness builds the truth from the
// scene and hands it over through agent::Policy::Grant (the room oracles) or
// gives the simulator the ideal detector (the detector oracle), never through
// the Observation. configs.json, run.json, episodes.csv, summary.csv,
// paired.csv and sweeps.csv mark these rows privileged, and so does every
// table of the report and the terminal.
//
//   rooms       the EAM's room-type layer is the ground truth on every cell of
//               the house, seen or not (a perfect classifier and a perfect
//               inpainter);
//   seen-rooms  the ground truth on the cells the agent has observed, nothing
//               predicted (a perfect classifier, today's knowledge of the unseen);
//   unseen-rooms  the ground truth on the cells not observed (a perfect
//               inpainter), the agent's own types on the observed ones;
//   detector    the ideal detector (sim::DetectorPreset("ideal")): every
//               labelled instance in view named, its whole mask, score 1, no
//               false positives or confusions; any policy.
//
// Beside them, what the breakdowns of the report need from the ground truth
// of an episode (EpisodeContext), computed by the harness for every row.
#pragma once

#include <string>
#include <vector>

#include "agent/policies/policy.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"

namespace zsn::bench {

struct OracleInfo {
  std::string name;
  std::string help;
  bool rooms = false;  // given to the policy (Grant); else the simulator's
};
const std::vector<OracleInfo>& Oracles();
const OracleInfo* FindOracle(const std::string& name);
// The names joined by '+' ("detector+rooms"), as the `privileged` column writes them.
std::string OracleText(const std::vector<std::string>& oracles);
// Checks a configuration's oracles (known names, at most one room oracle);
// errors name `where` and the known names.
void CheckOracles(const std::vector<std::string>& oracles, const std::string& where);

// What the room oracles among `oracles` give a policy, from the scene's room
// raster (Privileged::Rooms::kNone when there is none).
agent::Privileged PrivilegedTruth(const std::vector<std::string>& oracles, const sim::SceneModel& scene);

// An episode's ground-truth context, for the report's breakdowns: the
// house's rooms (0: unknown, the row's scene did not load), the target's
// instances that can be seen (with view points), and the doors between the
// start's room and the nearest room holding a target instance on the door
// graph (doors joining two rooms; the rooms entered on the way: 0 when the
// start's room holds one; -1 when the start lies in no room or no door path
// leads to one).
struct EpisodeContext {
  int house_rooms = 0;
  int target_instances = 0;
  int rooms_to_target = -1;
};
EpisodeContext DescribeEpisode(const sim::SceneModel& scene, const sim::Episode& episode);

// Rooms entered before the target's: the distinct rooms other than the
// start's, passages aside (hallways, entryways, stairs), whose floor the
// robot's trajectory stood on before it first stood in a room holding a
// target instance that can be seen (to the end when it never did); 0 when
// the start's room holds one; -1 when the start lies in no room or no room
// holds one. Ground truth, for the results only.
int RoomsBeforeTarget(const sim::SceneModel& scene, const sim::Episode& episode,
                      const std::vector<api::Pose>& trajectory);

// Where each exploration goal led, for the calibration of the chances the
// agent gave them (GoalChoice): for goal i, chosen at step s_i, 1 when the
// trajectory stood in a room holding a target instance that can be seen at
// some step in (s_i, s_{i+1}] (the next goal's step, or the episode's end),
// 0 when it did not, -1 when it already stood in one at s_i, when no room
// holds one, when s_i is not a step of the trajectory, or when the window is
// empty (the goal replaced at its own step, or chosen at the last). Ground
// truth, for the results only.
std::vector<int> GoalsLedToTarget(const sim::SceneModel& scene, const sim::Episode& episode,
                                  const std::vector<api::Pose>& trajectory, const std::vector<agent::GoalChoice>& goals);

}  // namespace zsn::bench
