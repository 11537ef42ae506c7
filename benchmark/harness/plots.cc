#include "benchmark/harness/plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "benchmark/harness/results.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A gnuplot string literal (double quotes, backslash escapes).
std::string GpString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string Pct(const std::string& v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", 100.0 * std::stod(v));
  return buf;
}

// The lines every script starts with: what it draws, and its terminal and
// output, which the caller may set (gnuplot -e "term='svg'; out='x.svg'").
std::string ScriptHead(const std::string& name, const std::string& what) {
  return "# " + what + ". Run: gnuplot -e \"term='svg'; out='" + name + ".svg'\" " + name + ".gp\n" +
         "if (!exists('term')) term = 'pngcairo'\nif (!exists('out')) out = '" + name + ".png'\n" +
         "eval \"set terminal \".term\nset output out\n";
}

bool HaveGnuplot() { return std::system("gnuplot --version >/dev/null 2>&1") == 0; }

// Both terminals: the script is run once per picture with `term` and `out` set.
const char* kTerminals[][2] = {{"png", "pngcairo size 960,540 font 'sans,11'"}, {"svg", "svg size 960,540 font 'sans,11'"}};
// The sweep plots' (three panels side by side).
const char* kWideTerminals[][2] = {{"png", "pngcairo size 1440,540 font 'sans,11'"}, {"svg", "svg size 1440,540 font 'sans,11'"}};

}  // namespace

namespace {

// The sweep plots of sweeps.csv (one a swept parameter): their names.
std::vector<std::string> SweepPlots(const CsvTable& t, const fs::path& plots) {
  const int param = t.Need("param"), base = t.Need("base"), value = t.Need("value");
  std::vector<std::string> params;
  for (const auto& r : t.rows) {
    if (std::find(params.begin(), params.end(), r[param]) == params.end()) params.push_back(r[param]);
  }
  const char* colours[] = {"#3c78b4", "#e69632", "#50a050", "#c83c3c", "#8c64b4", "#8c5a46", "#d278be", "#7f7f7f"};
  std::vector<std::string> names;
  for (const std::string& p : params) {
    // x: the values as numbers when every one is a number, else their order (labelled).
    std::vector<std::string> values, bases;
    for (const auto& r : t.rows) {
      if (r[param] != p) continue;
      if (std::find(values.begin(), values.end(), r[value]) == values.end()) values.push_back(r[value]);
      if (std::find(bases.begin(), bases.end(), r[base]) == bases.end()) bases.push_back(r[base]);
    }
    bool numeric = true;
    for (const std::string& v : values) {
      char* end = nullptr;
      std::strtod(v.c_str(), &end);
      numeric = numeric && !v.empty() && end && *end == '\0';
    }
    const std::string name = SweepPlotName(p);
    std::string dat;
    for (const std::string& b : bases) {
      dat += "# " + b + ": x label sr sr_lo sr_hi spl spl_lo spl_hi soft_spl soft_spl_lo soft_spl_hi (percent)\n";
      std::vector<std::pair<double, std::string>> lines;  // by x, so the lines and bands run left to right
      for (const auto& r : t.rows) {
        if (r[param] != p || r[base] != b) continue;
        const size_t k = std::find(values.begin(), values.end(), r[value]) - values.begin();
        const double x = numeric ? std::stod(r[value]) : static_cast<double>(k);
        std::string line = (numeric ? r[value] : std::to_string(k)) + " " + GpString(r[value]);
        for (const char* c : {"sr", "sr_lo", "sr_hi", "spl", "spl_lo", "spl_hi", "soft_spl", "soft_spl_lo", "soft_spl_hi"}) {
          line += " " + Pct(r[t.Need(c)]);
        }
        lines.push_back({x, line + "\n"});
      }
      std::stable_sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& l : lines) dat += l.second;
      dat += "\n\n";
    }
    scenes::WriteFileAtomic((plots / (name + ".dat")).string(), dat);
    std::string gp = ScriptHead(name, "SR, SPL and SoftSPL against " + p + " with 95% bootstrap bands over houses") +
                     "set multiplot layout 1,3 title " +
                     GpString("SR, SPL and SoftSPL against " + p + " (95% bands over houses)") +
                     " noenhanced\nset grid\nset key top right noenhanced\nset xlabel " + GpString(p) +
                     " noenhanced\nset yrange [0:102]\nset offsets graph 0.04, graph 0.04, 0, 0\nset style fill transparent solid 0.15 noborder\n";
    if (!numeric) gp += "set xrange [-0.3:" + std::to_string(values.size() - 1) + ".3]\n";
    for (const auto& [col, title] : {std::make_pair(3, "SR %"), std::make_pair(6, "SPL %"), std::make_pair(9, "SoftSPL %")}) {
      gp += "set ylabel '" + std::string(title) + "'\nplot ";
      for (size_t b = 0; b < bases.size(); ++b) {
        const std::string c = colours[b % 8], i = std::to_string(b);
        if (b > 0) gp += ", \\\n     ";
        gp += "'" + name + ".dat' index " + i + " using 1:" + std::to_string(col + 1) + ":" + std::to_string(col + 2) +
              " with filledcurves lc rgb '" + c + "' notitle, \\\n     '' index " + i + " using 1:" +
              std::to_string(col) + (numeric ? "" : ":xtic(2)") + " with linespoints lw 2 pt 7 lc rgb '" + c +
              "' title " + GpString(bases[b]);
      }
      gp += "\n";
    }
    gp += "unset multiplot\n";
    scenes::WriteFileAtomic((plots / (name + ".gp")).string(), gp);
    names.push_back(name);
  }
  return names;
}

}  // namespace

std::string SweepPlotName(const std::string& param) {
  std::string name = "sweep_";
  for (char c : param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

namespace {

// sr_spl.dat and sr_spl.gp from the summary; the configurations of its "all"
// rows, in its order.
std::vector<std::string> SrSplPlot(const CsvTable& summary, int s_config, int s_target, const fs::path& plots,
                                   const std::string& results_dir) {
  // SR and SPL per configuration (the "all" rows), in percent.
  std::string bars = "# config sr sr_lo sr_hi spl spl_lo spl_hi (percent; 95% bootstrap intervals)\n";
  std::vector<std::string> configs;
  std::vector<int> bar_columns;
  for (const char* name : {"sr", "sr_lo", "sr_hi", "spl", "spl_lo", "spl_hi"}) bar_columns.push_back(summary.Need(name));
  const int s_privileged = summary.Column("privileged");
  for (const auto& f : summary.rows) {
    if (f[s_target] != "all") continue;
    configs.push_back(f[s_config]);
    // An upper bound's bars say so (benchmark/harness/oracles.h).
    bars += GpString(f[s_config] + (s_privileged >= 0 && !f[s_privileged].empty() ? " [privileged]" : ""));
    for (const int c : bar_columns) bars += " " + Pct(f[c]);
    bars += "\n";
  }
  if (configs.empty()) throw Error(results_dir + ": summary.csv has no rows to plot");
  scenes::WriteFileAtomic((plots / "sr_spl.dat").string(), bars);
  std::string gp = ScriptHead("sr_spl", "SR and SPL per configuration with 95% bootstrap intervals") +
      "set title 'Success and SPL per configuration (95% bootstrap intervals)'\n"
      "set ylabel 'percent'\nset yrange [0:100]\nset grid ytics\n"
      "set style data histogram\nset style histogram errorbars gap 2 lw 1.5\n"
      "set style fill solid 0.75 border -1\nset boxwidth 0.9\nset key top right\nset xtics noenhanced\n"
      "plot 'sr_spl.dat' using 2:3:4:xtic(1) title 'SR' lc rgb '#3c78b4', \\\n"
      "     '' using 5:6:7 title 'SPL' lc rgb '#e69632'\n";
  scenes::WriteFileAtomic((plots / "sr_spl.gp").string(), gp);
  return configs;
}

// spl_d0.dat, spl_d0_bins.dat and spl_d0.gp: the episodes' SPL against d0.
void SplD0Plot(const CsvTable& episodes, const std::vector<std::string>& configs, const fs::path& plots) {
  // SPL against d0: points per configuration, and the means of 2 m bins.
  std::map<std::string, std::vector<std::pair<double, double>>> points;
  const int e_config = episodes.Need("config"), e_d0 = episodes.Need("d0"), e_spl = episodes.Need("spl");
  for (const auto& f : episodes.rows) points[f[e_config]].push_back({std::stod(f[e_d0]), std::stod(f[e_spl])});
  std::string pts, bins;
  std::string plot = "plot ";
  const char* colours[] = {"#3c78b4", "#e69632", "#50a050", "#c83c3c", "#8c64b4", "#8c5a46", "#d278be", "#7f7f7f"};
  int block = 0;
  for (size_t c = 0; c < configs.size(); ++c) {
    const auto it = points.find(configs[c]);
    if (it == points.end()) continue;
    pts += "# " + configs[c] + ": d0 spl\n";
    std::map<int, std::pair<double, int>> bin;  // 2 m bin -> (sum, n)
    for (const auto& [d0, spl] : it->second) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.4f %.4f\n", d0, spl);
      pts += buf;
      auto& b = bin[static_cast<int>(std::floor(d0 / 2.0))];
      b.first += spl;
      ++b.second;
    }
    pts += "\n\n";
    bins += "# " + configs[c] + ": bin centre, mean spl, n\n";
    for (const auto& [k, b] : bin) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.1f %.4f %d\n", 2.0 * k + 1.0, b.first / b.second, b.second);
      bins += buf;
    }
    bins += "\n\n";
    const std::string colour = colours[c % 8];
    if (block > 0) plot += ", \\\n     ";
    plot += "'spl_d0.dat' index " + std::to_string(block) + " using 1:2 with points pt 7 ps 0.5 lc rgb '" + colour +
            "' notitle, \\\n     'spl_d0_bins.dat' index " + std::to_string(block) +
            " using 1:2 with linespoints lw 2 pt 5 lc rgb '" + colour + "' title " + GpString(configs[c] + " (2 m bins)");
    ++block;
  }
  scenes::WriteFileAtomic((plots / "spl_d0.dat").string(), pts);
  scenes::WriteFileAtomic((plots / "spl_d0_bins.dat").string(), bins);
  std::string gp2 = ScriptHead("spl_d0", "SPL against the start geodesic d0") +
      "set title 'SPL against the start geodesic distance d0'\nset xlabel 'd0 (m)'\nset ylabel 'SPL'\n"
      "set yrange [-0.02:1.02]\nset grid\nset key top right noenhanced\n" +
      (block > 0 ? plot + "\n" : "plot NaN notitle\n");
  scenes::WriteFileAtomic((plots / "spl_d0.gp").string(), gp2);
}

// suc_epp.dat and suc_epp.gp where a configuration keeps a room map (its
// summary rows have suc and epp); adds the plot to `names` when written.
void SucEppPlot(const CsvTable& summary, int s_config, int s_target, const fs::path& plots,
                std::vector<std::string>& names) {
  // SUC and EPP per configuration that keeps a room map (the "all" rows).
  const int suc = summary.Column("suc"), epp = summary.Column("epp");
  std::string room = "# config suc epp (percent; policies with a room map)\n";
  int with = 0;
  if (suc >= 0 && epp >= 0) {
    for (const auto& f : summary.rows) {
      if (f[s_target] != "all" || f[suc].empty() || f[epp].empty()) continue;
      room += GpString(f[s_config]) + " " + Pct(f[suc]) + " " + Pct(f[epp]) + "\n";
      ++with;
    }
  }
  if (with > 0) {
    scenes::WriteFileAtomic((plots / "suc_epp.dat").string(), room);
    scenes::WriteFileAtomic((plots / "suc_epp.gp").string(),
                            ScriptHead("suc_epp", "SUC and EPP per configuration with a room map") +
                                "set title 'Room maps: SUC and EPP per configuration (episode ends)'\n"
                                "set ylabel 'percent'\nset yrange [0:100]\nset grid ytics\n"
                                "set style data histogram\nset style histogram clustered gap 2\n"
                                "set style fill solid 0.75 border -1\nset boxwidth 0.9\nset key top right\n"
                                "set xtics noenhanced rotate by -30\n"
                                "plot 'suc_epp.dat' using 2:xtic(1) title 'SUC' lc rgb '#50a050', \\\n"
                                "     '' using 3 title 'EPP' lc rgb '#8c64b4'\n");
    names.push_back("suc_epp");
  }
}

// Each plot of `names` drawn by gnuplot (PNG and SVG), or a note where there
// is no gnuplot.
PlotReport DrawPlots(const std::vector<std::string>& names, const fs::path& plots) {
  PlotReport report;
  if (!HaveGnuplot()) {
    report.note = "gnuplot not found: the data and scripts are in " + plots.string();
    return report;
  }
  for (const std::string& name : names) {
    const bool wide = name.rfind("sweep_", 0) == 0;
    for (const auto& t : wide ? kWideTerminals : kTerminals) {
      const fs::path out = plots / (std::string(name) + "." + t[0]);
      const std::string tmp = out.string() + ".tmp." + t[0];
      const std::string cmd = "cd " + ShellQuote(plots.string()) + " && gnuplot -e " +
                              ShellQuote(std::string("term=\"") + t[1] + "\"; out=\"" + fs::path(tmp).filename().string() + "\"") +
                              " " + ShellQuote(std::string(name) + ".gp") + " 2>" + ShellQuote(std::string(name) + ".log");
      if (std::system(cmd.c_str()) != 0 || !fs::exists(tmp) || fs::file_size(tmp) == 0) {
        fs::remove(tmp);
        throw Error("gnuplot failed on " + (plots / (std::string(name) + ".gp")).string() + "; see " +
                    (plots / (std::string(name) + ".log")).string());
      }
      fs::rename(tmp, out);
      report.files.push_back(out.string());
    }
    fs::remove(plots / (std::string(name) + ".log"));
  }
  return report;
}

}  // namespace

PlotReport WritePlots(const std::string& results_dir) {
  const fs::path dir(results_dir);
  const fs::path plots = dir / "plots";
  fs::create_directories(plots);
  const CsvTable summary = ReadCsvTable((dir / "summary.csv").string());
  const CsvTable episodes = ReadCsvTable((dir / "episodes.csv").string());
  const int s_config = summary.Need("config"), s_target = summary.Need("target");

  const std::vector<std::string> configs = SrSplPlot(summary, s_config, s_target, plots, results_dir);
  SplD0Plot(episodes, configs, plots);

  std::vector<std::string> names = {"sr_spl", "spl_d0"};
  SucEppPlot(summary, s_config, s_target, plots, names);

  // Sweeps: SR and SPL against the swept value, a line a swept configuration with its 95% band.
  if (fs::exists(dir / "sweeps.csv")) {
    for (std::string& name : SweepPlots(ReadCsvTable((dir / "sweeps.csv").string()), plots)) names.push_back(std::move(name));
  }

  return DrawPlots(names, plots);
}

}  // namespace zsn::bench
