// The decisions table (issue 32: does the map reach the decision?), written
// by `zsonbench run` / `report` as decisions.csv beside summary.csv. Per
// configuration, against the suite's reference:
//   same_trajectory     episodes whose poses equal the reference's, step for
//                       step (an ablation that is a no-op follows it always),
//                       of those both have a trajectory for (empty: none);
//   unlike_nearest      the mean share of an episode's frontier decisions
//                       that differ from nearest-frontier's;
//   rooms_before_target the mean rooms entered before the target's
//                       (RoomsBeforeTarget), and its paired difference from
//                       the reference with a 95% interval by house (the
//                       houses' episodes resampled together).
// Rows of builds before these columns leave their cells empty.
#pragma once

#include <map>
#include <string>

#include "benchmark/harness/results.h"

namespace zsn::bench {

// `episodes`: episodes.csv's text; `trajectories`: trajectories.jsonl's lines
// by (config, episode id); `configs`: in table order.
std::string DecisionsCsv(const CsvTable& episodes, const std::map<RowKey, std::string>& trajectories,
                         const std::vector<std::string>& configs, const std::string& reference, uint64_t seed);

}  // namespace zsn::bench
