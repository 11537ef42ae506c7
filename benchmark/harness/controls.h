// What a results folder says about where semantics help (issue 30), from its
// rows, as three files WriteResults writes beside summary.csv and the report's
// sections read:
//   upper_bounds.csv  every privileged configuration (oracles.h) against the
//                     configuration it bounds and against the suite's
//                     reference: the paired gap (SR, SPL, SoftSPL) with
//                     intervals over houses and the verdict (paired.h);
//   breakdown.csv     for pairs of configurations (each against the
//                     reference, each upper bound against its agent; any two
//                     with `zsonbench compare`), the paired difference within
//                     groups of episodes: by d0 band, by the house's number of
//                     rooms, by the rooms between the start and the target on
//                     the door graph, by target category and by the number of
//                     target instances in the house (EpisodeContext's columns);
//   sweeps.csv        per sweep point (suite.h's [[sweep]]), the means of SR,
//                     SPL and SoftSPL with 95% bootstrap intervals over houses:
//                     the curves of plots/sweep_<param>.png.
// Folders of older builds lack the context columns: the breakdown then has
// the d0 and category groups only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "benchmark/harness/paired.h"
#include "benchmark/harness/results.h"
#include "benchmark/harness/suite.h"
#include "benchmark/harness/taxonomy.h"

namespace zsn::bench {

struct UpperBound {
  std::string config, oracles, bounds, reference;
  PairedComparison against_bound;      // config - bounds (n = 0: no bound)
  PairedComparison against_reference;  // config - reference (n = 0: the reference is the bound, or missing)
};
std::vector<UpperBound> UpperBounds(const Suite& suite, const std::string& episodes_csv, const std::string& where);
extern const char* const kUpperBoundsHeader;
std::string UpperBoundsCsv(const std::vector<UpperBound>& bounds);
// The report's table, from upper_bounds.csv.
TextTable UpperBoundsTable(const CsvTable& upper_bounds);

// The breakdown's groups: dimension names and how an episode row falls in one.
struct BreakdownRow {
  std::string dimension, group;
  PairedComparison comparison;  // A - B on the group's episodes
};
// A - B within each group; groups without an episode both ran are left out.
std::vector<BreakdownRow> Breakdown(const CsvTable& episodes, const std::string& a, const std::string& b, uint64_t seed);
extern const char* const kBreakdownHeader;
std::string BreakdownCsv(const std::vector<BreakdownRow>& rows);
// The pairs breakdown.csv holds: each table configuration (not made by a
// sweep) against the reference, each privileged one against what it bounds.
std::vector<std::pair<std::string, std::string>> BreakdownPairs(const Suite& suite);
// Aligned lines for the terminal (`zsonbench compare`).
std::string FormatBreakdown(const std::vector<BreakdownRow>& rows);
// The report's table for one pair, from breakdown.csv.
TextTable BreakdownTable(const CsvTable& breakdown, const std::string& a, const std::string& b);

struct SweepCurvePoint {
  std::string param, base, value, config;
  bool privileged = false;
  int n = 0, houses = 0;
  MeanInterval sr, spl, soft_spl;
};
std::vector<SweepCurvePoint> SweepCurves(const Suite& suite, const CsvTable& episodes);
extern const char* const kSweepsHeader;
std::string SweepsCsv(const std::vector<SweepCurvePoint>& points);

}  // namespace zsn::bench
