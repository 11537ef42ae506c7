#include "benchmark/metrics/failure_reasons.h"

#include <gtest/gtest.h>

#include <set>

namespace zsn::bench {
namespace {

FailureEvidence OutOfSteps() {
  FailureEvidence e;
  e.called_stop = false;
  return e;
}

TEST(FailureReason, ASuccessHasNone) {
  FailureEvidence e;
  e.success = true;
  e.called_stop = true;
  e.stop_target = TargetTruth::kTarget;
  EXPECT_EQ(FailureReason(e), "");
}

TEST(FailureReason, AnErrorIsAnError) {
  FailureEvidence e;
  e.error = true;
  e.success = true;  // the metrics of a row that did not run mean nothing
  EXPECT_EQ(FailureReason(e), "error");
}

// Stopping for a target: what lies at the point the agent stopped for.
TEST(FailureReason, AStopAtATargetIsJudgedByWhatIsThere) {
  FailureEvidence e;
  e.called_stop = true;
  e.truly_seen = true;
  e.stop_target = TargetTruth::kTarget;
  EXPECT_EQ(FailureReason(e), "believed_not_reached:stop");
  e.stop_target = TargetTruth::kTargetNoView;
  EXPECT_EQ(FailureReason(e), "false_target:wrong_instance");
  e.stop_target = TargetTruth::kOtherObject;
  EXPECT_EQ(FailureReason(e), "false_target:confusion");
  e.stop_target = TargetTruth::kNothing;
  EXPECT_EQ(FailureReason(e), "false_target:false_positive");
}

// Stopping with nothing left to explore.
TEST(FailureReason, AStopWithNothingLeft) {
  FailureEvidence e;
  e.called_stop = true;
  EXPECT_EQ(FailureReason(e), "never_seen");
  e.truly_seen = true;
  EXPECT_EQ(FailureReason(e), "seen_not_believed");
  e.believed_true = true;
  EXPECT_EQ(FailureReason(e), "believed_not_reached:map");
}

TEST(FailureReason, OutOfSteps) {
  FailureEvidence e = OutOfSteps();
  EXPECT_EQ(FailureReason(e), "out_of_steps_exploring");
  e.stuck = true;
  EXPECT_EQ(FailureReason(e), "stuck");
  e.stuck = false;
  e.truly_seen = true;
  EXPECT_EQ(FailureReason(e), "seen_not_believed");
  e.believed_true = true;
  EXPECT_EQ(FailureReason(e), "believed_not_reached:map");  // believed, then dropped
  e.approaching_true = true;
  EXPECT_EQ(FailureReason(e), "believed_not_reached:time");
  e.stuck = true;
  EXPECT_EQ(FailureReason(e), "believed_not_reached:path");
}

// Every name FailureReason gives is on the list, and the list has no
// duplicates; error texts are told from reasons.
TEST(FailureReason, NamesAreOnTheList) {
  std::set<std::string> names;
  for (const FailureReasonInfo& r : FailureReasons()) {
    EXPECT_TRUE(names.insert(std::string(r.name)).second) << r.name;
    EXPECT_FALSE(r.meaning.empty());
  }
  EXPECT_EQ(names.size(), 12u);
  for (bool stop : {false, true}) {
    for (bool seen : {false, true}) {
      for (bool believed : {false, true}) {
        for (bool approaching : {false, true}) {
          for (bool stuck : {false, true}) {
            for (TargetTruth t : {TargetTruth::kNone, TargetTruth::kTarget, TargetTruth::kTargetNoView,
                                  TargetTruth::kOtherObject, TargetTruth::kNothing}) {
              FailureEvidence e;
              e.called_stop = stop;
              e.truly_seen = seen;
              e.believed_true = believed;
              e.approaching_true = approaching;
              e.stuck = stuck;
              e.stop_target = t;
              EXPECT_TRUE(names.count(std::string(FailureReason(e)))) << FailureReason(e);
            }
          }
        }
      }
    }
  }
  EXPECT_FALSE(IsErrorReason(""));
  EXPECT_FALSE(IsErrorReason("seen_not_believed"));
  EXPECT_TRUE(IsErrorReason("error"));
  EXPECT_TRUE(IsErrorReason("error: the start is off the navigable area"));
  EXPECT_TRUE(IsErrorReason("the scene would not load"));  // a row written before the list
}

TEST(TargetTruthName, Names) {
  EXPECT_EQ(TargetTruthName(TargetTruth::kNone), "");
  EXPECT_EQ(TargetTruthName(TargetTruth::kTarget), "target");
  EXPECT_EQ(TargetTruthName(TargetTruth::kTargetNoView), "target_no_view");
  EXPECT_EQ(TargetTruthName(TargetTruth::kOtherObject), "other_object");
  EXPECT_EQ(TargetTruthName(TargetTruth::kNothing), "nothing");
}

}  // namespace
}  // namespace zsn::bench
