// The privileged configurations (issue 30: positive controls). An oracle is
// ground truth that a configuration is given on purpose, to show what a
// perfect part would gain: an upper bound, never an agent. A suite names them
// per configuration (`oracle = "rooms"`); the harness builds the truth from the
// scene and hands it over through agent::Policy::Grant (the room oracles) or
// gives the simulator the ideal detector (the detector oracle), never through
// the Observation. Every results file and table marks these rows privileged.
//
//   rooms       the EAM's room-type layer is the ground truth on every cell of
//               the house, seen or not (a perfect classifier and a perfect
//               inpainter);
//   seen-rooms  the ground truth on the cells the agent has observed, nothing
//               predicted (a perfect classifier, today's knowledge of the unseen);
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
// house's rooms, the target's instances that can be seen (with view points),
// and the rooms between the start and the target on the door graph (doors
// joining two rooms; 0: the start's room holds a target instance; -1: the
// start lies in no room or no door path leads to one).
struct EpisodeContext {
  int house_rooms = 0;
  int target_instances = 0;
  int rooms_to_target = -1;
};
EpisodeContext DescribeEpisode(const sim::SceneModel& scene, const sim::Episode& episode);

}  // namespace zsn::bench
