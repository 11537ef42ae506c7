#include "benchmark/harness/taxonomy.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace zsn::bench {
namespace {

// Five rows of two configurations, with the columns the taxonomy reads.
const char* kRows =
    "config,success,called_stop,steps,failure_reason,true_detection_step,true_detection_distance,"
    "path_after_true_detection,path_after_seen\n"
    // a: a success seen at step 100 from 3 m, 5 m walked after it (8 m after the first, false, detection)
    "a,1,1,200,,100,3.000000,5.000000,8.000000\n"
    // a: out of steps after a true detection at step 400
    "a,0,0,500,seen_not_believed,400,2.000000,1.000000,1.000000\n"
    // a: a stop at a confused object, never truly seen
    "a,0,1,300,false_target:confusion,-1,,-1.000000,6.000000\n"
    // b: a success seen at step 50 from 2 m, 3 m after it; an error row
    "b,1,1,100,,50,2.000000,3.000000,-1.000000\n"
    "b,0,0,0,error: the scene would not load,-1,,-1.000000,-1.000000\n";

TEST(FailureTaxonomy, CountsAndTheApproachPerConfiguration) {
  const std::vector<ApproachSummary> s = SummariseApproach(ParseCsvTable(kRows, "rows"));
  ASSERT_EQ(s.size(), 2u);
  const ApproachSummary& a = s[0];
  EXPECT_EQ(a.config, "a");
  EXPECT_EQ(a.episodes, 3);
  EXPECT_EQ(a.successes, 1);
  EXPECT_EQ(a.truly_seen, 2);
  EXPECT_EQ(a.out_of_steps_after_true, 1);
  EXPECT_EQ(a.false_target_stops, 1);
  EXPECT_EQ(a.reasons.at("seen_not_believed"), 1);
  EXPECT_EQ(a.reasons.at("false_target:confusion"), 1);
  EXPECT_EQ(a.successes_seen, 1);
  EXPECT_DOUBLE_EQ(a.distance_at_true, 3.0);
  EXPECT_DOUBLE_EQ(a.path_after_true, 5.0);
  EXPECT_DOUBLE_EQ(a.path_after_first, 8.0);
  EXPECT_DOUBLE_EQ(a.steps_after_true_share, (100.0 + 100.0) / (200.0 + 500.0 + 300.0));
  const ApproachSummary& b = s[1];
  EXPECT_EQ(b.reasons.at("error"), 1);  // counted as an error, not as out of steps
  EXPECT_EQ(b.out_of_steps_after_true, 0);
  EXPECT_DOUBLE_EQ(b.path_after_first, 0.0);  // -1 (never) counts as nothing walked
  EXPECT_DOUBLE_EQ(b.steps_after_true_share, 0.5);

  const std::string failures = FailuresCsv(s);
  EXPECT_NE(failures.find("a,seen_not_believed,1,0.333333\n"), std::string::npos) << failures;
  EXPECT_NE(failures.find("a,never_seen,0,0.000000\n"), std::string::npos) << failures;
  EXPECT_NE(failures.find("b,error,1,0.500000\n"), std::string::npos) << failures;
  const std::string approach = ApproachCsv(s);
  EXPECT_NE(approach.find("a,3,1,2,1,0.333333,1,1,3.000000,5.000000,2.000000,8.000000,0.200000\n"), std::string::npos)
      << approach;
  const TextTable t = FailuresTable(s);
  ASSERT_EQ(t.header.size(), 6u);  // configuration, episodes, failed, and the three reasons that occur
  EXPECT_EQ(t.header[3], "seen_not_believed");
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"a", "3", "2", "1", "1", "0"}));
}

TEST(FailureTaxonomy, RowsOfOlderBuildsGiveNone) {
  EXPECT_TRUE(SummariseApproach(ParseCsvTable("config,success\na,1\n", "old")).empty());
}

TEST(FailureTaxonomy, AFailedRowWithoutAReasonIsAnError) {
  const char* rows =
      "config,success,called_stop,steps,failure_reason,true_detection_step,true_detection_distance,"
      "path_after_true_detection,path_after_seen\n"
      "a,0,0,500,,-1,,-1.000000,-1.000000\n";
  EXPECT_THROW(SummariseApproach(ParseCsvTable(rows, "rows")), FormatError);
}

}  // namespace
}  // namespace zsn::bench
