#include "benchmark/harness/paired.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "benchmark/harness/results.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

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
    "n_room,suc_diff,suc_lo,suc_hi,epp_diff,epp_lo,epp_hi,sr_config_only,sr_reference_only,mcnemar_p,houses,sr_mdd,"
    "spl_mdd,soft_spl_mdd,sr_design_effect,spl_design_effect";

PairedComparison ComparePaired(const std::string& config, const ScoresByEpisode& a, const std::string& reference,
                               const ScoresByEpisode& b, uint64_t seed) {
  PairedComparison c;
  c.config = config;
  c.reference = reference;
  std::vector<double> sr, spl, soft, suc, epp;
  std::vector<std::string> houses, room_houses_suc, room_houses_epp;
  int a_only = 0, b_only = 0;
  for (const auto& [id, x] : a) {  // episode order: by id, the same for every pair
    auto it = b.find(id);
    if (it == b.end()) continue;
    const EpisodeScores& y = it->second;
    sr.push_back(x.success - y.success);
    spl.push_back(x.spl - y.spl);
    soft.push_back(x.soft_spl - y.soft_spl);
    const std::string house = x.house.empty() ? id : x.house;
    houses.push_back(house);
    if (x.suc && y.suc) {
      suc.push_back(*x.suc - *y.suc);
      room_houses_suc.push_back(house);
    }
    if (x.epp && y.epp) {
      epp.push_back(*x.epp - *y.epp);
      room_houses_epp.push_back(house);
    }
    a_only += x.success > 0.5 && y.success <= 0.5;
    b_only += y.success > 0.5 && x.success <= 0.5;
  }
  c.n = static_cast<int>(sr.size());
  c.sr = ClusterBootstrapMean(sr, houses, seed);
  c.spl = ClusterBootstrapMean(spl, houses, seed + 1);
  c.soft_spl = ClusterBootstrapMean(soft, houses, seed + 2);
  c.suc = ClusterBootstrapMean(suc, room_houses_suc, seed + 3);
  c.epp = ClusterBootstrapMean(epp, room_houses_epp, seed + 4);
  c.mcnemar = ExactMcNemar(a_only, b_only);
  c.sr_power = ClusteredPower(sr, houses);
  c.spl_power = ClusteredPower(spl, houses);
  c.soft_spl_power = ClusteredPower(soft, houses);
  c.suc_power = ClusteredPower(suc, room_houses_suc);
  c.epp_power = ClusteredPower(epp, room_houses_epp);
  c.houses = c.sr_power.clusters;
  return c;
}

std::string Verdict(const MeanInterval& d, const Power& power) {
  if (d.n == 0) return "";
  // One house: its interval is a point, no evidence of a difference however far from 0.
  if (!std::isfinite(power.mdd)) return "cannot tell (too few houses for any power)";
  if (d.lo > 0.0 || d.hi < 0.0) return "differs";
  if (power.mdd == 0.0) return "no difference in any episode";  // every paired difference 0
  if (power.mdd >= 1.0) return "cannot tell (even 100 pts could go unseen)";
  char buf[96];
  std::snprintf(buf, sizeof buf, "cannot tell (under %.1f pts)", 100.0 * power.mdd);
  return buf;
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
  int scene = -1;
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "scene") scene = static_cast<int>(i);
  }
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
    if (scene >= 0) {
      s.house = f[scene];
    } else {
      const size_t colon = f[id].rfind(':');
      s.house = colon == std::string::npos ? f[id] : f[id].substr(0, colon);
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
  row += "," + std::to_string(c.houses);
  for (const Power* p : {&c.sr_power, &c.spl_power, &c.soft_spl_power}) row += "," + (std::isfinite(p->mdd) ? Num(p->mdd) : "inf");
  row += "," + Num(c.sr_power.design_effect) + "," + Num(c.spl_power.design_effect);
  return row;
}

std::string FormatComparison(const PairedComparison& c) {
  char buf[256];
  std::string out = c.config + " - " + c.reference + " over " + std::to_string(c.n) + " episodes both ran in " +
                    std::to_string(c.houses) + " houses (paired, 95% bootstrap over houses)\n";
  auto line = [&](const char* name, const MeanInterval& m, double scale, const char* unit, const Power* power) {
    if (m.n == 0) {
      std::snprintf(buf, sizeof buf, "  %-8s  (no episodes with both)", name);
    } else {
      std::snprintf(buf, sizeof buf, "  %-8s %+7.1f%s [%+.1f, %+.1f]  (n %d)", name, scale * m.mean, unit, scale * m.lo,
                    scale * m.hi, m.n);
    }
    out += buf;
    if (m.n > 0 && power) {
      std::snprintf(buf, sizeof buf, "  smallest detectable %.1f%s (80%% power, 5%% level; design effect %.2f): %s",
                    scale * power->mdd, unit, power->design_effect, Verdict(m, *power).c_str());
      out += buf;
    }
    out += "\n";
  };
  line("SR", c.sr, 100.0, " pts", &c.sr_power);
  line("SPL", c.spl, 100.0, " pts", &c.spl_power);
  line("SoftSPL", c.soft_spl, 100.0, " pts", &c.soft_spl_power);
  line("SUC", c.suc, 100.0, " pts", nullptr);
  line("EPP", c.epp, 100.0, " pts", nullptr);
  std::snprintf(buf, sizeof buf, "  McNemar (SR): %d episodes only %s succeeded, %d only %s; exact p = %.4g\n",
                c.mcnemar.a_only, c.config.c_str(), c.mcnemar.b_only, c.reference.c_str(), c.mcnemar.p);
  out += buf;
  return out;
}

}  // namespace zsn::bench
