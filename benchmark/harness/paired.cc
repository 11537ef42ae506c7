#include "benchmark/harness/paired.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "benchmark/harness/results.h"
#include "scenes/layout/file_io.h"
#include "sim/api/error.h"

namespace zsn::bench {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

}  // namespace

const char* const kPairedHeader =
    "config,reference,n,sr_diff,sr_lo,sr_hi,spl_diff,spl_lo,spl_hi,soft_spl_diff,soft_spl_lo,soft_spl_hi,"
    "n_room,suc_diff,suc_lo,suc_hi,epp_diff,epp_lo,epp_hi,sr_config_only,sr_reference_only,mcnemar_p";

PairedComparison ComparePaired(const std::string& config, const ScoresByEpisode& a, const std::string& reference,
                               const ScoresByEpisode& b, uint64_t seed) {
  PairedComparison c;
  c.config = config;
  c.reference = reference;
  std::vector<double> sr, spl, soft, suc, epp;
  int a_only = 0, b_only = 0;
  for (const auto& [id, x] : a) {  // episode order: by id, the same for every pair
    auto it = b.find(id);
    if (it == b.end()) continue;
    const EpisodeScores& y = it->second;
    sr.push_back(x.success - y.success);
    spl.push_back(x.spl - y.spl);
    soft.push_back(x.soft_spl - y.soft_spl);
    if (x.suc && y.suc) suc.push_back(*x.suc - *y.suc);
    if (x.epp && y.epp) epp.push_back(*x.epp - *y.epp);
    a_only += x.success > 0.5 && y.success <= 0.5;
    b_only += y.success > 0.5 && x.success <= 0.5;
  }
  c.n = static_cast<int>(sr.size());
  c.sr = BootstrapMean(sr, seed);
  c.spl = BootstrapMean(spl, seed + 1);
  c.soft_spl = BootstrapMean(soft, seed + 2);
  c.suc = BootstrapMean(suc, seed + 3);
  c.epp = BootstrapMean(epp, seed + 4);
  c.mcnemar = ExactMcNemar(a_only, b_only);
  return c;
}

std::map<std::string, ScoresByEpisode> ReadScores(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw FormatError(where + ": empty (no header)");
  const std::vector<std::string> header = SplitCsvLine(line);
  auto column = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    throw FormatError(where + ": no column '" + name + "'");
  };
  const int config = column("config"), id = column("episode_id"), success = column("success"), spl = column("spl"),
            soft = column("soft_spl"), suc = column("suc"), epp = column("epp");
  std::map<std::string, ScoresByEpisode> out;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsvLine(line);
    if (f.size() != header.size()) {
      throw FormatError(where + ":" + std::to_string(number) + ": " + std::to_string(f.size()) + " fields, the header has " +
                        std::to_string(header.size()));
    }
    EpisodeScores s;
    try {
      s.success = std::stod(f[success]);
      s.spl = std::stod(f[spl]);
      s.soft_spl = std::stod(f[soft]);
      if (!f[suc].empty()) s.suc = std::stod(f[suc]);
      if (!f[epp].empty()) s.epp = std::stod(f[epp]);
    } catch (const std::exception&) {
      throw FormatError(where + ":" + std::to_string(number) + ": a score that is not a number");
    }
    out[f[config]][f[id]] = s;
  }
  return out;
}

std::string PairedRow(const PairedComparison& c) {
  std::string row = scenes::CsvField(c.config) + "," + scenes::CsvField(c.reference) + "," + std::to_string(c.n);
  for (const MeanInterval* m : {&c.sr, &c.spl, &c.soft_spl}) row += "," + Num(m->mean) + "," + Num(m->lo) + "," + Num(m->hi);
  row += "," + std::to_string(c.suc.n);
  for (const MeanInterval* m : {&c.suc, &c.epp}) {
    row += m->n ? "," + Num(m->mean) + "," + Num(m->lo) + "," + Num(m->hi) : ",,,";
  }
  row += "," + std::to_string(c.mcnemar.a_only) + "," + std::to_string(c.mcnemar.b_only) + "," + Num(c.mcnemar.p);
  return row;
}

std::string FormatComparison(const PairedComparison& c) {
  char buf[256];
  std::string out = c.config + " - " + c.reference + " over " + std::to_string(c.n) + " episodes both ran (paired, 95% bootstrap)\n";
  auto line = [&](const char* name, const MeanInterval& m, double scale, const char* unit) {
    if (m.n == 0) {
      std::snprintf(buf, sizeof buf, "  %-8s  (no episodes with both)\n", name);
    } else {
      std::snprintf(buf, sizeof buf, "  %-8s %+7.1f%s [%+.1f, %+.1f]  (n %d)\n", name, scale * m.mean, unit, scale * m.lo,
                    scale * m.hi, m.n);
    }
    out += buf;
  };
  line("SR", c.sr, 100.0, " pts");
  line("SPL", c.spl, 100.0, " pts");
  line("SoftSPL", c.soft_spl, 100.0, " pts");
  line("SUC", c.suc, 100.0, " pts");
  line("EPP", c.epp, 100.0, " pts");
  std::snprintf(buf, sizeof buf, "  McNemar (SR): %d episodes only %s succeeded, %d only %s; exact p = %.4g\n",
                c.mcnemar.a_only, c.config.c_str(), c.mcnemar.b_only, c.reference.c_str(), c.mcnemar.p);
  out += buf;
  return out;
}

}  // namespace zsn::bench
