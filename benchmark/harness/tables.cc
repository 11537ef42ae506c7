#include "benchmark/harness/tables.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <cstdio>
#include <sstream>
#include <vector>

#include "benchmark/harness/results.h"
#include "core/error.h"

namespace zsn::bench {

std::string SummaryTable(const std::string& text, const std::string& where) {
  const CsvTable t = ParseCsvTable(text, where);
  auto column = [&](const std::string& name) { return static_cast<size_t>(t.Need(name)); };
  const size_t config = column("config"), target = column("target"), n = column("n");
  struct Metric {
    const char* name;
    const char* title;
    double scale;
    const char* format;
  };
  const Metric metrics[] = {{"sr", "SR %", 100.0, "%.1f [%.1f, %.1f]"},
                            {"spl", "SPL %", 100.0, "%.1f [%.1f, %.1f]"},
                            {"soft_spl", "SoftSPL %", 100.0, "%.1f [%.1f, %.1f]"},
                            {"dtg", "DTG m", 1.0, "%.2f [%.2f, %.2f]"}};
  std::vector<std::vector<std::string>> rows = {{"configuration", "n"}};
  std::vector<std::array<size_t, 3>> columns;  // mean, lo, hi of each metric
  for (const Metric& m : metrics) {
    rows[0].push_back(m.title);
    columns.push_back({column(m.name), column(std::string(m.name) + "_lo"), column(std::string(m.name) + "_hi")});
  }
  // The room map's scores (the EAM policies'; "-" for the others), where
  // the summary has them and some configuration does.
  struct RoomScore {
    const char* name;
    const char* title;
  };
  std::vector<std::pair<RoomScore, int>> room_scores;
  for (const RoomScore r : {RoomScore{"suc", "SUC %"}, RoomScore{"epp", "EPP %"}}) {
    const int c = t.Column(r.name);
    if (c < 0) continue;
    const bool any = std::any_of(t.rows.begin(), t.rows.end(), [&](const auto& f) { return !f[c].empty(); });
    if (!any) continue;
    room_scores.push_back({r, c});
    rows[0].push_back(r.title);
  }
  const int privileged = t.Column("privileged");
  int number = 1;
  for (const std::vector<std::string>& f : t.rows) {
    ++number;
    if (f[target] != "all") continue;
    // An upper bound is marked as such (benchmark/harness/oracles.h).
    const std::string mark = privileged >= 0 && !f[privileged].empty() ? " [privileged: " + f[privileged] + "]" : "";
    std::vector<std::string> row = {f[config] + mark, f[n]};
    for (size_t k = 0; k < std::size(metrics); ++k) {
      const Metric& m = metrics[k];
      const auto [c, lo, hi] = columns[k];
      char buf[96];
      try {
        std::snprintf(buf, sizeof buf, m.format, m.scale * std::stod(f[c]), m.scale * std::stod(f[lo]),
                      m.scale * std::stod(f[hi]));
      } catch (const std::exception&) {
        throw FormatError(where + ":" + std::to_string(number) + ": " + m.name + " is not a number");
      }
      row.push_back(buf);
    }
    for (const auto& [r, c] : room_scores) {
      if (f[c].empty()) {
        row.push_back("-");
        continue;
      }
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1f", 100.0 * CsvNumber(f[c], where + ":" + std::to_string(number) + ": " + r.name));
      row.push_back(buf);
    }
    rows.push_back(row);
  }
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) width[i] = std::max(width[i], r[i].size());
  }
  std::string out;
  for (const auto& r : rows) {
    std::string l;
    for (size_t i = 0; i < r.size(); ++i) {
      // The name left-aligned, the numbers right-aligned.
      const std::string pad(width[i] - r[i].size(), ' ');
      l += (i == 0 ? r[i] + pad : pad + r[i]) + (i + 1 < r.size() ? "   " : "");
    }
    out += l + "\n";
  }
  return out;
}

}  // namespace zsn::bench
