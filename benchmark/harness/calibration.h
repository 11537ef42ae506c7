// The calibration table (issue 32: is a frontier's value what it claims?),
// written by `zsonbench run` / `report` as calibration.csv beside
// decisions.csv. The agent gives each exploration goal a chance that the
// target is found there (GoalChoice: MHR's embedded reasoner, the chance of
// the region behind a frontier or near an object); the harness says where
// each goal led (GoalsLedToTarget: into a target's room before the next
// goal). Per configuration whose goals carry chances, one row for all of
// them and one per bin of the chance:
//   goals        goals in the bin whose outcome is known (the robot was not
//                already in a target's room when it chose it);
//   mean_chance  the chances' mean;
//   led_share    the share that led into a target's room before the next
//                goal, with a 95% interval by house (a house's goals
//                resampled together);
//   brier        the mean squared difference of chance and outcome.
// A calibrated value has led_share near mean_chance in every bin. The
// outcome asks less than the chance claims (a region 6 m deep may hold the
// target past the next goal), so led_share below mean_chance is expected
// where goals are switched often. Goals come from trajectories.jsonl's
// "goals"; rows of earlier builds have none and count nothing.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "benchmark/harness/results.h"

namespace zsn::bench {

// The bins' upper edges (the first bin starts at 0; the last holds 1).
const std::vector<double>& CalibrationBins();

// `episodes`: episodes.csv's table (for each row's house); `trajectories`:
// trajectories.jsonl's lines by (config, episode id); `configs` in table
// order with each one's privileged text ("" when it has no oracle).
std::string CalibrationCsv(const CsvTable& episodes, const std::map<RowKey, std::string>& trajectories,
                           const std::vector<std::pair<std::string, std::string>>& configs, uint64_t seed);

}  // namespace zsn::bench
