// Runs a suite: every (configuration, episode) pair, on N worker threads, each
// episode in a fresh Env (so rows do not depend on which worker ran what). Rows
// are appended to the partial files as they finish, so a crash or kill -9 loses
// only the episodes in flight, and running again skips the rows already there.
// At the end the result files of results.h are written. An exception inside an
// episode becomes that row's failure_reason.
//
// Shards: with shard_count N > 1, only the pairs whose index in suite order is
// shard_index - 1 modulo N run (into results/<suite>/shard-K-of-N by
// default); `zsonbench merge` joins the shard folders.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "benchmark/harness/suite.h"

namespace zsn::bench {

struct RunOptions {
  int workers = 1;
  std::string out_dir;    // default results/<suite name>[/shard-K-of-N]
  std::string cache_dir;  // where data sets live (default $ZSN_CACHE or .cache/zsonbench)
  int shard_index = 1;    // 1..shard_count
  int shard_count = 1;
  bool progress = true;   // a progress line with rate and ETA on stderr
  // Rows of a configuration whose settings changed since they were made
  // (row_settings.h): without force the run stops naming what changed; with
  // it those rows are dropped and run again.
  bool force = false;
  // Called after each row this run writes is on disk (under the writers'
  // lock), with the count of rows written so far this run: e.g. a test that
  // crashes a run at a given row.
  std::function<void(int rows_written)> after_row;
};

struct RunReport {
  std::string out_dir;
  int rows = 0;       // in episodes.csv
  int ran = 0;        // this time
  int resumed = 0;    // found in the partial files
  int dropped = 0;    // rows of changed configurations dropped (force)
  int failures = 0;   // rows with a failure_reason
  int missing = 0;    // pairs of the suite not in this folder (other shards')
  // Said before the run (stderr): configurations whose rows come from more
  // than one build (row_settings.h).
  std::vector<std::string> warnings;
};

// A row's seed (its agent's and its simulated sensors' randomness): the
// suite's seed mixed with the episode id, the same for every configuration,
// so configurations compared on an episode see the same detector noise
// (common random numbers: paired differences measure the configurations, not
// the noise). The rule is recorded in configs.json ("seeding").
// A row of a suite with `seeds` has the id "<episode id>@s<seed>", and that
// seed stands in for the suite's; without `seeds` an id is taken as it is.
uint64_t RowSeed(const Suite& suite, const std::string& episode_id);
std::string SeededEpisodeId(const std::string& episode_id, uint64_t seed);
// (the episode file's id, the seed) of a row's id; no seed for a plain id.
std::pair<std::string, std::optional<uint64_t>> SplitSeededEpisodeId(const std::string& row_id);

// "K/N" -> (K, N); errors name the text.
std::pair<int, int> ParseShard(const std::string& text);

// The shard of a Slurm job array task: K = SLURM_ARRAY_TASK_ID -
// SLURM_ARRAY_TASK_MIN + 1 (arrays may start at 0 or 1), N =
// SLURM_ARRAY_TASK_COUNT; nullopt outside an array (no count set). `env`
// reads a variable (null when unset); values that do not fit are errors
// naming the variables.
std::optional<std::pair<int, int>> ShardFromSlurm(const std::function<const char*(const char*)>& env);

RunReport RunSuite(const Suite& suite, const RunOptions& options);

}  // namespace zsn::bench
