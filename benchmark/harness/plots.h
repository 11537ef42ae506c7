// Plots of a results folder with gnuplot (PNG and SVG, under plots/):
//   sr_spl   SR and SPL per configuration, bars with 95% bootstrap intervals;
//   spl_d0   SPL against the start geodesic d0, one point per episode and a
//            line through the means of 2 m bins, per configuration;
//   suc_epp  SUC and EPP per configuration that keeps a room map (when any does);
//   sweep_<param>  per [[sweep]] parameter (sweeps.csv), SR, SPL and SoftSPL
//            against its values, a line per swept configuration with its 95% band
//            over houses (x: the values when all are numbers, else in order).
// The data (.dat) and the gnuplot scripts (.gp) stay beside the pictures, so a
// figure can be restyled and redrawn by hand. Without gnuplot on the PATH the
// data and scripts are still written and the report says so.
#pragma once

#include <string>
#include <vector>

namespace zsn::bench {

struct PlotReport {
  std::vector<std::string> files;  // pictures written
  std::string note;                // why there are none, when there are none
};

PlotReport WritePlots(const std::string& results_dir);

// The name (no extension) of a swept setting's plot under plots/: "sweep_" and
// the setting with every character but letters and digits as '_'.
std::string SweepPlotName(const std::string& param);

}  // namespace zsn::bench
