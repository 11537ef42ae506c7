// The failure taxonomy and the approach to the target, per configuration,
// from the rows of episodes.csv (its failure_reason and the target's
// sightings, judged by the ground truth: benchmark/harness/target_sightings.h):
// how many episodes failed for each reason, and what the agent did once a
// real target instance had been detected. Written as failures.csv and
// approach.csv beside the summary; the report shows both.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "benchmark/harness/results.h"

namespace zsn::bench {

struct ApproachSummary {
  std::string config;
  int episodes = 0, successes = 0;
  std::map<std::string, int> reasons;  // failure reason -> episodes ("error" for every error row)
  int truly_seen = 0;                 // episodes with a detection on a real target instance
  int out_of_steps_after_true = 0;    // failed, out of steps, after a true detection
  int false_target_stops = 0;         // stopped at a false target (false_target:*)
  // Over the successes with a true detection: the robot's geodesic distance
  // to the goal at the first true detection, the path walked after it, and
  // the path after the first detection of any kind (one a row, means; rows
  // whose robot was off the grid at that detection, without a distance, left out).
  int successes_seen = 0;
  double distance_at_true = 0.0, path_after_true = 0.0, path_after_first = 0.0;
  double steps_after_true_share = 0.0;  // steps after the first true detection over all steps, all episodes
};

// Configurations in the order of their first row. Rows of older builds
// (without the sighting columns) give an empty list.
std::vector<ApproachSummary> SummariseApproach(const CsvTable& episodes);

// failures.csv: config,reason,episodes,share (share of the configuration's
// episodes; every reason of the fixed list, zeros included).
std::string FailuresCsv(const std::vector<ApproachSummary>& summaries);
// approach.csv: one row a configuration.
std::string ApproachCsv(const std::vector<ApproachSummary>& summaries);

// The report's two tables (header, rows of text): failures by reason (the
// reasons some configuration has, as counts), and the approach.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
TextTable FailuresTable(const std::vector<ApproachSummary>& summaries);
TextTable ApproachTable(const std::vector<ApproachSummary>& summaries);

}  // namespace zsn::bench
