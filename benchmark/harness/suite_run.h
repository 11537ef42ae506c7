// The parts of one `zsonbench run` that every way of running rows shares
// (worker threads in runner.cc, MPI ranks in mpi_runner.cc): reading the
// suite's data, resuming (the rows already done, their settings), the list of
// rows to run, running one row into its three output lines, recording a
// finished row (appended to the partial files at once) and writing the result
// files at the end. Internal to benchmark/harness.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchmark/harness/results.h"
#include "benchmark/harness/runner.h"
#include "sim/env/env.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"

namespace zsn::bench {

// A row of the suite: indices into the suite's configurations and episodes.
struct RowItem {
  size_t config = 0;
  size_t episode = 0;
};

// The three lines a finished row adds (episodes.csv, timing.csv, trajectories.jsonl).
struct RowOutput {
  std::string row, timing, trajectory;
};

class SuiteRun {
 public:
  // Reads the data set's episodes (errors name the suite's key and the command
  // that makes what is missing). Writes nothing.
  SuiteRun(const Suite& suite, const RunOptions& options);

  // Resume and plan (the process that writes the files): reads the partial
  // files and the recorded settings, drops or refuses the rows of changed
  // configurations (RunOptions::force), records the settings of now and lists
  // the rows of this shard still to run, in suite order.
  void Prepare();
  const std::vector<RowItem>& todo() const { return todo_; }

  const sim::Episode& episode(const RowItem& item) const { return episodes_.at(item.episode); }
  // The scene file of a row's episode.
  std::string ScenePath(const RowItem& item) const;
  // Runs one row on its (loaded) scene; a null scene is a row whose scene
  // would not load (`load_error`). Safe to call from many threads, each with
  // its own `renderers` (or none: a renderer made for the row).
  RowOutput Run(const RowItem& item, const std::shared_ptr<const sim::SceneModel>& scene,
                const std::string& load_error = "", sim::RendererCache* renderers = nullptr) const;
  // Appends a finished row to the partial files (not thread-safe: the caller
  // holds a lock); an append error (a full disk) throws, and what is on disk stays.
  void Record(const RowItem& item, const RowOutput& out);
  // Writes the result files; `info` is merged into run.json (how it ran).
  RunReport Finish(nlohmann::json info);

  const RunReport& report() const { return report_; }
  std::string progress_label() const;
  // After Prepare: "NAME: N rows to run (M resumed), estimated T min with W
  // workers (basis)": from the mean time of each configuration's rows already
  // in the folder, else a guess from its policy and the episodes' d0.
  std::string EstimateLine(int workers) const;

 private:
  const Suite& suite_;
  RunOptions options_;
  std::string folder_;  // the data set's
  std::vector<sim::Episode> episodes_;
  std::vector<std::string> ids_;
  RunReport report_;
  ResultSet done_;
  std::map<std::string, nlohmann::json> now_;  // settings by configuration
  std::vector<RowItem> todo_;
  std::unique_ptr<PartialWriter> writer_;
};

}  // namespace zsn::bench
