#include "benchmark/harness/controls.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "benchmark/harness/oracles.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::bench {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string Pts(double v, bool sign) {
  char buf[32];
  std::snprintf(buf, sizeof buf, sign ? "%+.1f" : "%.1f", 100.0 * v);
  return buf;
}

double ToNumber(const std::string& s, const std::string& where) { return CsvNumber(s, where); }

// The scores of one configuration's rows (as ReadScores reads them).
ScoresByEpisode ScoresOf(const CsvTable& t, const std::string& config,
                         const std::function<bool(const std::vector<std::string>&)>& keep = nullptr) {
  const int c = t.Need("config"), id = t.Need("episode_id"), scene = t.Column("scene"), success = t.Need("success");
  const int spl = t.Need("spl"), soft = t.Need("soft_spl"), suc = t.Column("suc"), epp = t.Column("epp");
  ScoresByEpisode out;
  for (const auto& r : t.rows) {
    if (r[c] != config || (keep && !keep(r))) continue;
    EpisodeScores s;
    s.success = ToNumber(r[success], t.where);
    s.spl = ToNumber(r[spl], t.where);
    s.soft_spl = ToNumber(r[soft], t.where);
    if (suc >= 0 && !r[suc].empty()) s.suc = ToNumber(r[suc], t.where);
    if (epp >= 0 && !r[epp].empty()) s.epp = ToNumber(r[epp], t.where);
    // The house: the scene, else the episode id before its last ':' (as ReadScores).
    const size_t colon = r[id].rfind(':');
    s.house = scene >= 0 ? r[scene] : colon == std::string::npos ? r[id] : r[id].substr(0, colon);
    out[r[id]] = s;
  }
  return out;
}

// "+12.3 [+4.0, +20.1]" in points.
std::string DiffText(const MeanInterval& m) {
  if (m.n == 0) return "";
  return Pts(m.mean, true) + " [" + Pts(m.lo, true) + ", " + Pts(m.hi, true) + "]";
}

std::string ComparisonFields(const PairedComparison& c) {
  std::string out = "," + std::to_string(c.n) + "," + std::to_string(c.houses);
  const std::pair<const MeanInterval*, const Power*> metrics[] = {
      {&c.sr, &c.sr_power}, {&c.spl, &c.spl_power}, {&c.soft_spl, &c.soft_spl_power}};
  for (const auto& [m, p] : metrics) {
    if (c.n == 0) {
      out += ",,,,,";
      continue;
    }
    out += "," + Num(m->mean) + "," + Num(m->lo) + "," + Num(m->hi) + "," + (std::isfinite(p->mdd) ? Num(p->mdd) : "inf") +
           "," + scenes::CsvField(Verdict(*m, *p));
  }
  return out;
}

std::string ComparisonColumns(const std::string& prefix) {
  std::string out = "," + prefix + "n," + prefix + "houses";
  for (const char* m : {"sr", "spl", "soft_spl"}) {
    const std::string p = prefix + m;
    out += "," + p + "_diff," + p + "_lo," + p + "_hi," + p + "_mdd," + p + "_verdict";
  }
  return out;
}

// "+12.3 [+4.0, +20.1] differs" from a CSV row's columns of one metric.
std::string CellOf(const CsvTable& t, const std::vector<std::string>& r, const std::string& p) {
  const int d = t.Column(p + "_diff");
  if (d < 0 || r[d].empty()) return "";
  MeanInterval m;
  m.n = 1;
  m.mean = ToNumber(r[d], t.where);
  m.lo = ToNumber(r[t.Need(p + "_lo")], t.where);
  m.hi = ToNumber(r[t.Need(p + "_hi")], t.where);
  return DiffText(m) + " " + r[t.Need(p + "_verdict")];
}

struct Dimension {
  const char* name;
  const char* column;  // of episodes.csv; a folder without it has no such groups
  // The group of a value, with its order.
  std::function<std::pair<double, std::string>(const std::string&)> group;
};

std::pair<double, std::string> Bin(double v, const std::vector<double>& edges, const char* unit) {
  if (v < edges.front()) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "<%g%s", edges.front(), unit);
    return {edges.front() - 1.0, buf};
  }
  for (size_t k = 0; k + 1 < edges.size(); ++k) {
    if (v < edges[k + 1]) {
      char buf[48];
      if (edges[k + 1] - edges[k] == 1.0) {
        std::snprintf(buf, sizeof buf, "%g%s", edges[k], unit);
      } else {
        std::snprintf(buf, sizeof buf, "%g-%g%s", edges[k], edges[k + 1] - (unit[0] ? 0.0 : 1.0), unit);
      }
      return {edges[k], buf};
    }
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g+%s", edges.back(), unit);
  return {edges.back(), buf};
}

const std::vector<Dimension>& Dimensions() {
  static const std::vector<Dimension> d = {
      {"d0", "d0", [](const std::string& v) { return Bin(CsvNumber(v, "d0"), {0, 5, 10, 15, 20, 25, 30}, " m"); }},
      {"house rooms", "house_rooms",
       [](const std::string& v) { return Bin(CsvNumber(v, "house_rooms"), {1, 4, 7, 10, 13}, ""); }},
      {"rooms to the target", "rooms_to_target",
       [](const std::string& v) {
         const double n = CsvNumber(v, "rooms_to_target");
         return n < 0 ? std::make_pair(1e9, std::string("no door path")) : Bin(n, {0, 1, 2, 3, 4}, "");
       }},
      {"target", "target", [](const std::string& v) { return std::make_pair(0.0, v); }},
      {"target instances", "target_instances",
       [](const std::string& v) { return Bin(CsvNumber(v, "target_instances"), {1, 2, 3, 4}, ""); }},
  };
  return d;
}

}  // namespace

const char* const kUpperBoundsHeader = "config,oracles,bounds,reference";

std::vector<UpperBound> UpperBounds(const Suite& suite, const std::string& episodes_csv, const std::string& where) {
  std::vector<UpperBound> out;
  const CsvTable t = ParseCsvTable(episodes_csv, where);
  const std::string reference = suite.reference.empty() ? suite.configs.front().name : suite.reference;
  const uint64_t seed = suite.seed + 11;  // paired.csv's bootstrap seed
  for (const SuiteConfig& c : suite.configs) {
    if (!c.privileged()) continue;
    UpperBound u;
    u.config = c.name;
    u.oracles = OracleText(c.oracles);
    u.bounds = BoundOf(suite, c);
    u.reference = reference;
    const ScoresByEpisode mine = ScoresOf(t, c.name);
    if (mine.empty()) continue;
    if (!u.bounds.empty()) {
      const ScoresByEpisode b = ScoresOf(t, u.bounds);
      if (!b.empty()) u.against_bound = ComparePaired(c.name, mine, u.bounds, b, seed);
    }
    if (reference != u.bounds && reference != c.name) {
      const ScoresByEpisode r = ScoresOf(t, reference);
      if (!r.empty()) u.against_reference = ComparePaired(c.name, mine, reference, r, seed);
    }
    out.push_back(std::move(u));
  }
  return out;
}

std::string UpperBoundsCsv(const std::vector<UpperBound>& bounds) {
  std::string out = std::string(kUpperBoundsHeader) + ComparisonColumns("bound_") + ComparisonColumns("reference_") + "\n";
  for (const UpperBound& u : bounds) {
    out += scenes::CsvField(u.config) + "," + scenes::CsvField(u.oracles) + "," + scenes::CsvField(u.bounds) + "," +
           scenes::CsvField(u.reference) + ComparisonFields(u.against_bound) + ComparisonFields(u.against_reference) + "\n";
  }
  return out;
}

TextTable UpperBoundsTable(const CsvTable& t) {
  TextTable out{{"upper bound", "oracles", "bounds", "n", "SR gap (pts)", "SPL gap", "reference", "SR minus reference",
                 "SPL minus reference"},
                {}};
  const int config = t.Need("config"), oracles = t.Need("oracles"), bounds = t.Need("bounds"), ref = t.Need("reference");
  const int n = t.Need("bound_n");
  for (const auto& r : t.rows) {
    out.rows.push_back({r[config], r[oracles], r[bounds].empty() ? "(none)" : r[bounds], r[n], CellOf(t, r, "bound_sr"),
                        CellOf(t, r, "bound_spl"), r[ref], CellOf(t, r, "reference_sr"), CellOf(t, r, "reference_spl")});
  }
  return out;
}

std::vector<BreakdownRow> Breakdown(const CsvTable& t, const std::string& a, const std::string& b, uint64_t seed) {
  std::vector<BreakdownRow> out;
  const int id = t.Need("episode_id"), config = t.Need("config");
  for (const Dimension& d : Dimensions()) {
    const int col = t.Column(d.column);
    if (col < 0) continue;
    // The episode's group, from any row that has it (the context is the
    // episode's, the same in every row; a row whose scene did not load has none).
    std::map<std::string, std::pair<double, std::string>> group_of;
    for (const auto& r : t.rows) {
      if ((r[config] == a || r[config] == b) && !r[col].empty() && !group_of.count(r[id])) group_of[r[id]] = d.group(r[col]);
    }
    std::set<std::pair<double, std::string>> groups;
    for (const auto& [e, g] : group_of) groups.insert(g);
    for (const auto& g : groups) {
      auto in = [&](const std::vector<std::string>& r) {
        const auto it = group_of.find(r[id]);
        return it != group_of.end() && it->second == g;
      };
      const ScoresByEpisode sa = ScoresOf(t, a, in), sb = ScoresOf(t, b, in);
      BreakdownRow row{d.name, g.second, ComparePaired(a, sa, b, sb, seed)};
      if (row.comparison.n > 0) out.push_back(std::move(row));
    }
  }
  return out;
}

const char* const kBreakdownHeader = "config,reference,dimension,group";

std::string BreakdownCsv(const std::vector<BreakdownRow>& rows) {
  std::string out = std::string(kBreakdownHeader) + ComparisonColumns("") + "\n";
  for (const BreakdownRow& r : rows) {
    out += scenes::CsvField(r.comparison.config) + "," + scenes::CsvField(r.comparison.reference) + "," +
           scenes::CsvField(r.dimension) + "," + scenes::CsvField(r.group) + ComparisonFields(r.comparison) + "\n";
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> BreakdownPairs(const Suite& suite) {
  std::set<std::string> swept;
  for (const Sweep& w : suite.sweeps) {
    for (const SweepPoint& p : w.points) {
      if (p.config != p.base) swept.insert(p.config);
    }
  }
  const std::string reference = suite.reference.empty() ? suite.configs.front().name : suite.reference;
  std::vector<std::pair<std::string, std::string>> out;
  for (const SuiteConfig& c : suite.configs) {
    if (c.name == reference || swept.count(c.name)) continue;
    out.push_back({c.name, reference});
    const std::string bound = BoundOf(suite, c);
    if (!bound.empty() && bound != reference) out.push_back({c.name, bound});
  }
  return out;
}

std::string FormatBreakdown(const std::vector<BreakdownRow>& rows) {
  std::string out;
  std::string last;
  char buf[320];
  for (const BreakdownRow& r : rows) {
    if (r.dimension != last) out += "  by " + r.dimension + ":\n";
    last = r.dimension;
    const PairedComparison& c = r.comparison;
    std::snprintf(buf, sizeof buf, "    %-14s n %4d in %3d houses   SR %-22s %-28s SPL %-22s %s\n", r.group.c_str(), c.n,
                  c.houses, DiffText(c.sr).c_str(), Verdict(c.sr, c.sr_power).c_str(), DiffText(c.spl).c_str(),
                  Verdict(c.spl, c.spl_power).c_str());
    out += buf;
  }
  return out;
}

TextTable BreakdownTable(const CsvTable& t, const std::string& a, const std::string& b) {
  TextTable out{{"by", "group", "n", "houses", "SR diff (pts)", "SPL diff (pts)"}, {}};
  const int config = t.Need("config"), ref = t.Need("reference"), dim = t.Need("dimension"), group = t.Need("group");
  const int n = t.Need("n"), houses = t.Need("houses");
  for (const auto& r : t.rows) {
    if (r[config] != a || r[ref] != b) continue;
    out.rows.push_back({r[dim], r[group], r[n], r[houses], CellOf(t, r, "sr"), CellOf(t, r, "spl")});
  }
  return out;
}

const char* const kSweepsHeader =
    "param,base,value,config,privileged,n,houses,sr,sr_lo,sr_hi,spl,spl_lo,spl_hi,soft_spl,soft_spl_lo,soft_spl_hi";

std::vector<SweepCurvePoint> SweepCurves(const Suite& suite, const CsvTable& t) {
  std::vector<SweepCurvePoint> out;
  const int config = t.Need("config"), scene = t.Need("scene"), success = t.Need("success"), spl = t.Need("spl");
  const int soft = t.Need("soft_spl"), rooms = t.Column("house_rooms");
  for (const Sweep& w : suite.sweeps) {
    if (w.houses && rooms < 0) continue;  // rows of a build before the context columns
    for (const SweepPoint& p : w.points) {
      SweepCurvePoint c{w.param, p.base, p.value, p.config};
      for (const SuiteConfig& sc : suite.configs) c.privileged = c.privileged || (sc.name == p.config && sc.privileged());
      std::vector<double> s, l, f;
      std::vector<std::string> houses;
      for (const auto& r : t.rows) {
        if (r[config] != p.config) continue;
        if (w.houses && (r[rooms].empty() || !HouseRoomsMatch(p.value, static_cast<int>(ToNumber(r[rooms], t.where))))) {
          continue;  // another house, or a row without its context
        }
        s.push_back(ToNumber(r[success], t.where));
        l.push_back(ToNumber(r[spl], t.where));
        f.push_back(ToNumber(r[soft], t.where));
        houses.push_back(r[scene]);
      }
      c.n = static_cast<int>(s.size());
      c.houses = static_cast<int>(std::set<std::string>(houses.begin(), houses.end()).size());
      if (c.n == 0) continue;
      c.sr = ClusterBootstrapMean(s, houses, suite.seed + 7);
      c.spl = ClusterBootstrapMean(l, houses, suite.seed + 7);
      c.soft_spl = ClusterBootstrapMean(f, houses, suite.seed + 7);
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::string SweepsCsv(const std::vector<SweepCurvePoint>& points) {
  std::string out = std::string(kSweepsHeader) + "\n";
  for (const SweepCurvePoint& p : points) {
    out += scenes::CsvField(p.param) + "," + scenes::CsvField(p.base) + "," + scenes::CsvField(p.value) + "," +
           scenes::CsvField(p.config) + "," + (p.privileged ? "1" : "0") + "," + std::to_string(p.n) + "," +
           std::to_string(p.houses);
    for (const MeanInterval* m : {&p.sr, &p.spl, &p.soft_spl}) out += "," + Num(m->mean) + "," + Num(m->lo) + "," + Num(m->hi);
    out += "\n";
  }
  return out;
}

}  // namespace zsn::bench
