// The files of a results folder and the one code path that writes them, for a
// run, a shard of a run, or shards merged:
//   rows.partial.csv, timing.partial.csv, trajectories.partial.jsonl
//                 appended a line per finished row (flushed, the rows fsynced):
//                 what a resumed run or a merge reads back;
//   episodes.csv  one row per episode and configuration, in suite order: the
//                 flags, seed, limits in force, metrics, stop and failure reasons
//                 (byte-identical whatever the number of workers or shards);
//   timing.csv    seconds per part per row (physics, render, perception,
//                 mapping, planning), which vary from run to run;
//   trajectories.jsonl  the pose at every step of every row, in suite order;
//   summary.csv   per configuration, and per configuration and target
//                 category: n and means of SR, SPL, SoftSPL, DTG with 95%
//                 bootstrap intervals over houses (the episodes of a house
//                 resampled together), and the number of houses;
//   paired.csv    every configuration against the suite's reference on the
//                 episodes both ran, with house-level intervals and the
//                 minimum detectable differences (paired.h);
//   run.json      the suite as read, the settings of each configuration
//                 (row_settings.h), the episode ids in order, git revision (at
//                 build time), versions, host, workers, shard;
//   configs.json  the settings each configuration's rows were made under.
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchmark/harness/run_episode.h"
#include "benchmark/harness/suite.h"

namespace zsn::bench {

using RowKey = std::pair<std::string, std::string>;  // (configuration, episode id)

struct ResultSet {
  using Lines = std::map<RowKey, std::string>;
  std::map<RowKey, std::string> rows;          // episodes.csv lines, no newline
  std::map<RowKey, std::string> timing;        // timing.csv lines
  std::map<RowKey, std::string> trajectories;  // trajectories.jsonl lines
};

extern const char* const kEpisodesHeader;
extern const char* const kTimingHeader;

std::string ParamsText(const SuiteConfig& config);
std::string EpisodeRow(const Suite& suite, const SuiteConfig& config, const sim::Episode& episode, uint64_t seed,
                       const EpisodeResult& result);
std::string TimingRow(const SuiteConfig& config, const sim::Episode& episode, const EpisodeResult& result);
std::string TrajectoryLine(const SuiteConfig& config, const sim::Episode& episode, const EpisodeResult& result);

// The fields of one CSV line as scenes::CsvField writes them.
std::vector<std::string> SplitCsvLine(const std::string& line);

// A results CSV file (summary.csv, episodes.csv, paired.csv, timing.csv): its
// header and rows, columns found by name, for the readers of a folder
// (report, plots, tables).
struct CsvTable {
  std::string where;  // the file, for errors
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // The column's index; -1 when the header has none.
  int Column(const std::string& name) const;
  // The same, or a FormatError naming the file and the column.
  int Need(const std::string& name) const;
};
// Every row has the header's width (else a FormatError naming the line);
// blank lines are skipped; no header is an error.
CsvTable ParseCsvTable(const std::string& text, const std::string& where);
CsvTable ReadCsvTable(const std::string& path);
// A field read wholly as a number, or a FormatError naming `where` and the text.
double CsvNumber(const std::string& field, const std::string& where);
// A number as the result files write it ("%.6f"; "inf").
std::string CsvNum(double v);

// Reads the partial files of `dir` into `into` (whole lines only: a line cut
// short by a crash is dropped, and the file made to end with a newline again).
void ReadPartials(const std::string& dir, ResultSet& into);

// Replaces the partial files of `dir` with the lines of `set` (each file
// written to a temporary name and renamed).
void WritePartials(const std::string& dir, const ResultSet& set);

// Appends finished rows to the partial files of a folder.
class PartialWriter {
 public:
  explicit PartialWriter(const std::string& dir);
  ~PartialWriter();
  PartialWriter(const PartialWriter&) = delete;
  PartialWriter& operator=(const PartialWriter&) = delete;
  // Not thread-safe: the caller holds its lock.
  void Append(const std::string& row, const std::string& timing, const std::string& trajectory);

 private:
  FILE* rows_ = nullptr;
  FILE* timing_ = nullptr;
  FILE* trajectories_ = nullptr;
};

struct WrittenResults {
  int rows = 0;      // in episodes.csv
  int failures = 0;  // rows with a failure_reason
  int missing = 0;   // (configuration, episode) pairs of the suite without a row
};

// The suite's rows from `set` in suite order (configurations, then the
// episodes in `episode_ids` order), the summary and run.json (`run_info` is
// merged into it) into `dir`; every file written atomically.
WrittenResults WriteResults(const Suite& suite, const std::vector<std::string>& episode_ids, const ResultSet& set,
                            const std::string& dir, const nlohmann::json& run_info);

// The suite block of run.json, to check that shards belong to one suite.
nlohmann::json SuiteJson(const Suite& suite);
// Host, git revision and library versions for run.json.
nlohmann::json Provenance();

struct MergeReport {
  std::string out_dir;
  int shards = 0;
  WrittenResults written;
};

// Merges the folders of `zsonbench run --shard K/N` (any number, any order) of
// `suite` into `out_dir`, which also gets merged partial files (a later run
// there resumes and fills in what is missing). Shards of another suite, or two
// different rows for one (configuration, episode), are errors naming the folder.
MergeReport MergeResults(const Suite& suite, const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace zsn::bench
