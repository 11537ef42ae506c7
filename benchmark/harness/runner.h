// Runs a suite: every (configuration, episode) pair, on N worker threads, each
// episode in a fresh Env (so rows do not depend on which worker ran what). Rows
// are appended to `rows.partial.csv` as they finish (flushed to disk each), so
// a crash or kill -9 loses only the episodes in flight, and running again skips
// the rows already there. At the end:
//   episodes.csv  one row per episode and configuration, in suite order: the
//                 flags, seed, limits in force, metrics, stop and failure reasons
//                 (byte-identical whatever the number of workers);
//   timing.csv    seconds per part per row (physics, render, agent), which vary;
//   summary.csv   per configuration, and per configuration and target category:
//                 means of SR, SPL, SoftSPL, DTG with 95% bootstrap intervals;
//   run.json      the suite as read, git revision, versions, host, workers.
// An exception inside an episode becomes that row's failure_reason.
#pragma once

#include <string>

#include "benchmark/harness/suite.h"

namespace zsn::bench {

struct RunOptions {
  int workers = 1;
  std::string out_dir;    // default results/<suite name>
  std::string cache_dir;  // where data sets live (default $ZSN_CACHE or .cache/zsonbench)
};

struct RunReport {
  std::string out_dir;
  int rows = 0;       // in episodes.csv
  int ran = 0;        // this time
  int resumed = 0;    // found in rows.partial.csv
  int failures = 0;   // rows with a failure_reason
};

RunReport RunSuite(const Suite& suite, const RunOptions& options);

}  // namespace zsn::bench
