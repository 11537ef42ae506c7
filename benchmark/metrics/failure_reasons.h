// Why an episode failed, from a fixed list (VLFM's failure modes, split as the
// approach to a target needs): the harness gathers the evidence from the
// ground truth (which detections were of a real target instance, what lies
// where the agent believed its target was) and from what the agent reports
// of its own beliefs; FailureReason names the one reason. A success has none.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace zsn::bench {

// What lies at a point the agent took for its target (ground truth).
enum class TargetTruth {
  kNone,           // no point (the agent did not stop at a target)
  kTarget,         // an instance of the target category with view points (a goal of the episode)
  kTargetNoView,   // an instance of the target category that no navigable cell sees (not a goal)
  kOtherObject,    // an object of another category: the target confused with it
  kNothing,        // no object there: a false positive
};

// "target", "target_no_view", "other_object", "nothing"; "" for kNone.
std::string_view TargetTruthName(TargetTruth t);

struct FailureEvidence {
  bool error = false;            // the episode did not run to its end (an exception)
  bool success = false;
  bool called_stop = false;
  TargetTruth stop_target = TargetTruth::kNone;  // where the agent stopped believing it had reached the target
  bool truly_seen = false;       // a detection named the target on a real target instance
  bool believed_true = false;    // the agent came to believe a target where a real one is
  bool approaching_true = false; // at the end the agent was going to a believed target where a real one is
  bool stuck = false;            // the robot stayed in a small circle over the last steps (harness: Stuck)
};

// The fixed list, in the order a report lists them.
struct FailureReasonInfo {
  std::string_view name;
  std::string_view meaning;
};
const std::vector<FailureReasonInfo>& FailureReasons();

// "" for a success, else one name of FailureReasons() ("error" for an episode
// that did not run: the row's failure_reason adds the message).
std::string_view FailureReason(const FailureEvidence& e);

// Whether a row's failure_reason says the episode did not run: "error" or
// "error: ..." (and, for rows written before the list, any text not on it).
bool IsErrorReason(std::string_view reason);

}  // namespace zsn::bench
