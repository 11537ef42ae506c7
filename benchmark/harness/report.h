// `zsonbench report RESULTS`: the report of a results folder, from its files
// only (run.json, summary.csv, paired.csv, episodes.csv, timing.csv,
// trajectories.jsonl, plots/):
//   report.md    the summary table (SR, SPL, SoftSPL, DTG, SUC, EPP with their
//                95% intervals), the paired differences against the suite's
//                reference, the worst cases (slowest episode, failure and stop
//                reasons per configuration), the per-category table, the plots
//                (linked) and a trajectory picture per configuration on one
//                episode they all ran (report/, PNG);
//   report.html  (with `html`) one self-contained page: the same tables, the
//                plots as inline SVG, and a sortable per-episode table with each
//                row's trajectory picture (JPEG data URLs; at most
//                `max_pictures` of them, the rest say so).
// Both have "Beside the paper" when some configurations carry the names of
// the paper's rows (benchmark/paper/tables.json; benchmark/suites/paper.toml
// uses them): our numbers beside the paper's, and per ordering the paper
// claims (ours > ESC > Frontier, ...) whether ours are in that order, with
// the paired differences of neighbouring rows.
// Pictures need the houses (the data set's scene files under the cache);
// without them the report says so and has none. Missing plots are drawn
// first (plots.h). The page runs one small script (sorting) and marks
// itself ready when it ran (`data-ready` on <body>), and records any script
// error (`data-errors`), so a browser test can check it.
#pragma once

#include <string>
#include <vector>

namespace zsn::bench {

struct ReportOptions {
  bool html = false;
  std::string cache_dir;   // where data sets live (default $ZSN_CACHE or .cache/zsonbench)
  int max_pictures = 300;  // per-episode pictures in the page (0: none)
  int thumbnail_width = 360;
  // The paper's numbers (a shipped path): rows whose configuration names it
  // lists are set beside them, with a sentence per ordering it claims. Empty:
  // no such section.
  std::string paper_tables = "benchmark/paper/tables.json";
};

struct ReportFiles {
  std::string markdown;              // RESULTS/report.md
  std::string html;                  // RESULTS/report.html (with html)
  std::vector<std::string> pictures; // trajectory PNGs written under RESULTS/report/
  int embedded_pictures = 0;         // in the page
  std::string note;                  // what is left out and why (no houses, no plots)
};

ReportFiles WriteReport(const std::string& results_dir, const ReportOptions& options = {});

}  // namespace zsn::bench
