#include "benchmark/metrics/failure_reasons.h"

namespace zsn::bench {

const std::vector<FailureReasonInfo>& FailureReasons() {
  static const std::vector<FailureReasonInfo> list = {
      {"never_seen", "stopped with nothing left to explore, no true detection of the target"},
      {"out_of_steps_exploring", "the step budget ran out before any detection of a real target"},
      {"seen_not_believed", "a real target was detected but never believed"},
      {"believed_not_reached:time", "going to a believed, real target when the step budget ran out"},
      {"believed_not_reached:path", "going to a believed, real target but stuck on the way"},
      {"believed_not_reached:map", "a real target was believed, then dropped (no way near it on the agent's map, or no longer believed)"},
      {"believed_not_reached:stop", "stopped at a real target, but not on a view point of it (too far, or not in view)"},
      {"false_target:false_positive", "stopped at a target where there is no object"},
      {"false_target:confusion", "stopped at an object of another category taken for the target"},
      {"false_target:wrong_instance", "stopped at a target-category object that is not a goal (no navigable cell sees it)"},
      {"stuck", "the step budget ran out with the robot stuck in one place"},
      {"error", "the episode did not run to its end (the row says why)"},
  };
  return list;
}

std::string_view TargetTruthName(TargetTruth t) {
  switch (t) {
    case TargetTruth::kTarget: return "target";
    case TargetTruth::kTargetNoView: return "target_no_view";
    case TargetTruth::kOtherObject: return "other_object";
    case TargetTruth::kNothing: return "nothing";
    case TargetTruth::kNone: break;
  }
  return "";
}

std::string_view FailureReason(const FailureEvidence& e) {
  if (e.error) return "error";
  if (e.success) return "";
  if (e.called_stop) {
    switch (e.stop_target) {
      case TargetTruth::kTarget: return "believed_not_reached:stop";
      case TargetTruth::kTargetNoView: return "false_target:wrong_instance";
      case TargetTruth::kOtherObject: return "false_target:confusion";
      case TargetTruth::kNothing: return "false_target:false_positive";
      case TargetTruth::kNone: break;
    }
    // Stopped with nothing left to go to.
    if (!e.truly_seen) return "never_seen";
    return e.believed_true ? "believed_not_reached:map" : "seen_not_believed";
  }
  // Out of steps.
  if (e.approaching_true) return e.stuck ? "believed_not_reached:path" : "believed_not_reached:time";
  if (e.stuck) return "stuck";
  if (!e.truly_seen) return "out_of_steps_exploring";
  return e.believed_true ? "believed_not_reached:map" : "seen_not_believed";
}

bool IsErrorReason(std::string_view reason) {
  if (reason.empty()) return false;
  if (reason == "error" || reason.substr(0, 7) == "error: ") return true;
  for (const FailureReasonInfo& r : FailureReasons()) {
    if (r.name == reason) return false;
  }
  return true;  // an exception's message, as rows before the list carried it
}

}  // namespace zsn::bench
