// Aligned tables for the terminal from a results folder's CSV files, so a run
// ends with something a person reads at a glance (the files stay the record).
#pragma once

#include <string>

namespace zsn::bench {

// The configurations' "all" rows of summary.csv text: configuration, n, and SR,
// SPL, SoftSPL (percent) and DTG (metres), each with its 95% interval, in
// columns as wide as their widest cell. A file without the columns is a
// FormatError naming `where`.
std::string SummaryTable(const std::string& summary_csv, const std::string& where);

}  // namespace zsn::bench
