// ESC-style frontier scoring (Zhou et al., "ESC: Exploration with Soft
// Commonsense Constraints for Zero-shot Object Navigation", ICML 2023) on the
// shared navigation loop: no room map; each frontier is scored by soft rules
//   object rule  the target is near objects it co-occurs with:
//                S_obj = max over objects seen within near_distance of the
//                frontier of P(target in a room | that object in it);
//   room rule    the target is in rooms that hold it, the room guessed from
//                the objects seen near the frontier:
//                S_room = sum_r P(target | r) P(r | those objects) (naive
//                Bayes over the room prior; the prior alone when none);
//   distance     nearer frontiers first: d = path length / the longest
//                candidate's;
// and the frontier with the largest w_object S_obj + w_room S_room -
// w_distance d (plus switch_margin for the current one) is explored. For a
// choice of one frontier, maximising ESC's probabilistic soft logic objective
// (weighted rule satisfactions) is this weighted sum. The probabilities come
// from the same commonsense tables as the embedded reasoner
// (agent/reasoning/commonsense.h, counted from MP3D train rooms and ProcTHOR).
//
// With a Reasoner (flag `reasoner` = embedded, openai or random instead of
// "tables") the same rules take their probabilities from its answers, as ESC
// asks its LLM: the room rule's P(target | r) is the reply to kRooms (asked
// once an episode), P(r | objects near a frontier) the reply to kClassify for
// those objects (uniform when none; asked once an episode per set of
// objects), and the object rule's score of an object the reply to kObjects
// (asked for the categories not yet scored). A failed reply scores 0 (uniform
// for kClassify). docs/agents.md says what differs from ESC.
#pragma once

#include <memory>
#include <string>

#include "agent/policies/goal_selector.h"
#include "agent/reasoning/reasoner.h"

namespace zsn::agent {

struct EscConfig {
  double w_object = 1.0;
  double w_room = 1.0;
  double w_distance = 1.0;
  double near_distance = 2.5;   // m between an object and a frontier's centroid
  double switch_margin = 0.15;  // score the current frontier is given over the others
  double min_confidence = 1.0;  // summed detection scores of an object hypothesis taken as seen
  std::string commonsense;      // tables (default agent/reasoning/models/commonsense.json)
};

// The rules over the commonsense tables.
std::unique_ptr<GoalSelector> MakeEscSelector(const EscConfig& config);
// The rules over a Reasoner's answers (config.commonsense unused).
std::unique_ptr<GoalSelector> MakeEscSelector(const EscConfig& config, std::unique_ptr<reasoning::Reasoner> reasoner);

}  // namespace zsn::agent
