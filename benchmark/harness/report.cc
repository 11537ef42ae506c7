#include "benchmark/harness/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agent/reasoning/openai.h"
#include "benchmark/harness/controls.h"
#include "benchmark/harness/paired.h"
#include "benchmark/harness/plots.h"
#include "benchmark/harness/results.h"
#include "benchmark/harness/taxonomy.h"
#include "benchmark/metrics/failure_reasons.h"
#include "benchmark/harness/show.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "scenes/layout/layout_json.h"
#include "core/error.h"
#include "core/shipped.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

using Csv = CsvTable;

Csv ReadCsv(const fs::path& path) { return ReadCsvTable(path.string()); }

double Number(const std::string& s, const std::string& where) { return CsvNumber(s, where); }

std::string Format(const char* format, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

// "mean [lo, hi]" of columns name, name_lo, name_hi, scaled; "" where empty.
std::string WithInterval(const Csv& t, const std::vector<std::string>& row, const std::string& name, double scale,
                         int decimals, bool sign = false) {
  const int c = t.Column(name);
  if (c < 0 || row[c].empty()) return "";
  // paired.csv names the difference sr_diff and its interval sr_lo, sr_hi.
  const bool diff = name.size() > 5 && name.compare(name.size() - 5, 5, "_diff") == 0;
  const std::string base = diff ? name.substr(0, name.size() - 5) : name;
  const int lo = t.Need(base + "_lo"), hi = t.Need(base + "_hi");
  const std::string f = std::string(sign ? "%+." : "%.") + std::to_string(decimals) + "f";
  const std::string g = "%." + std::to_string(decimals) + "f";
  return Format(f.c_str(), scale * Number(row[c], t.where)) + " [" + Format(g.c_str(), scale * Number(row[lo], t.where)) +
         ", " + Format(g.c_str(), scale * Number(row[hi], t.where)) + "]";
}

// One table for both outputs: a header and rows of cell text.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> numeric;  // per column: sorted as numbers in the page
};

std::string Markdown(const Table& t) {
  auto cell = [](std::string s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string out = "|";
  for (const std::string& h : t.header) out += " " + cell(h) + " |";
  out += "\n|";
  for (size_t i = 0; i < t.header.size(); ++i) out += i < t.numeric.size() && t.numeric[i] ? "---:|" : "---|";
  out += "\n";
  for (const auto& r : t.rows) {
    out += "|";
    for (const std::string& c : r) out += " " + cell(c) + " |";
    out += "\n";
  }
  return out;
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// `extra`: per row, HTML appended as a last cell (the pictures).
std::string Html(const Table& t, const std::string& id, const std::vector<std::string>& extra = {},
                 const std::string& extra_title = "") {
  std::string out = "<table class=\"sortable\" id=\"" + id + "\"><thead><tr>";
  for (size_t i = 0; i < t.header.size(); ++i) {
    const bool num = i < t.numeric.size() && t.numeric[i];
    out += "<th data-type=\"" + std::string(num ? "number" : "text") + "\">" + Escape(t.header[i]) + "</th>";
  }
  if (!extra.empty()) out += "<th data-type=\"none\">" + Escape(extra_title) + "</th>";
  out += "</tr></thead><tbody>\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    out += "<tr>";
    for (size_t i = 0; i < t.rows[r].size(); ++i) {
      const bool num = i < t.numeric.size() && t.numeric[i];
      out += num ? "<td class=\"num\">" : "<td>";
      out += Escape(t.rows[r][i]) + "</td>";
    }
    if (!extra.empty()) out += "<td>" + (r < extra.size() ? extra[r] : "") + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

Table SummaryTable(const Csv& s) {
  Table t{{"configuration", "n", "houses", "SR %", "SPL %", "SoftSPL %", "DTG m", "SUC %", "EPP %", "forward share %",
           "out of steps %"},
          {},
          {false, true, true, true, true, true, true, true, true, true, true}};
  const int config = s.Need("config"), target = s.Need("target"), n = s.Need("n"), houses = s.Column("houses");
  const int privileged = s.Column("privileged");
  for (const auto& r : s.rows) {
    if (r[target] != "all") continue;
    const std::string mark = privileged >= 0 && !r[privileged].empty() ? " [privileged: " + r[privileged] + "]" : "";
    auto plain = [&](const std::string& name) {
      const int c = s.Column(name);
      return c < 0 || r[c].empty() ? std::string() : Format("%.1f", 100.0 * Number(r[c], s.where));
    };
    t.rows.push_back({r[config] + mark, r[n], houses < 0 ? "" : r[houses], WithInterval(s, r, "sr", 100, 1), WithInterval(s, r, "spl", 100, 1),
                      WithInterval(s, r, "soft_spl", 100, 1), WithInterval(s, r, "dtg", 1, 2), plain("suc"), plain("epp"),
                      plain("forward_share"), plain("out_of_steps")});
  }
  return t;
}

Table CategoryTable(const Csv& s) {
  Table t{{"configuration", "target", "n", "SR %", "SPL %"}, {}, {false, false, true, true, true}};
  const int config = s.Need("config"), target = s.Need("target"), n = s.Need("n");
  for (const auto& r : s.rows) {
    if (r[target] == "all") continue;
    t.rows.push_back({r[config], r[target], r[n], WithInterval(s, r, "sr", 100, 1), WithInterval(s, r, "spl", 100, 1)});
  }
  return t;
}

// "differs" when the interval of `name`_diff lies clear of 0, else "cannot tell"
// with the minimum detectable difference `name`_mdd (paired.h's Verdict); ""
// for a paired.csv of a build before the power columns.
std::string PairedVerdict(const Csv& p, const std::vector<std::string>& r, const std::string& name) {
  const int d = p.Column(name + "_diff"), lo = p.Column(name + "_lo"), hi = p.Column(name + "_hi"), mdd = p.Column(name + "_mdd");
  if (d < 0 || lo < 0 || hi < 0 || mdd < 0 || r[d].empty() || r[mdd].empty()) return "";
  MeanInterval m;
  m.n = 1;
  m.mean = Number(r[d], p.where);
  m.lo = Number(r[lo], p.where);
  m.hi = Number(r[hi], p.where);
  Power power;
  power.mdd = r[mdd] == "inf" ? std::numeric_limits<double>::infinity() : Number(r[mdd], p.where);
  return Verdict(m, power);
}

Table PairedTable(const Csv& p) {
  Table t{{"configuration", "reference", "n", "houses", "SR diff (pts)", "SR: can it tell", "SPL diff", "SPL: can it tell",
           "SoftSPL diff", "SoftSPL: can it tell", "SUC diff", "EPP diff", "solved only by it / only by the reference",
           "McNemar p"},
          {},
          {false, false, true, true, true, false, true, false, true, false, true, true, false, true}};
  const int config = p.Need("config"), ref = p.Need("reference"), n = p.Need("n"), houses = p.Column("houses");
  const int only_a = p.Need("sr_config_only"), only_b = p.Need("sr_reference_only"), mc = p.Need("mcnemar_p");
  for (const auto& r : p.rows) {
    t.rows.push_back({r[config], r[ref], r[n], houses < 0 ? "" : r[houses], WithInterval(p, r, "sr_diff", 100, 1, true),
                      PairedVerdict(p, r, "sr"), WithInterval(p, r, "spl_diff", 100, 1, true), PairedVerdict(p, r, "spl"),
                      WithInterval(p, r, "soft_spl_diff", 100, 1, true), PairedVerdict(p, r, "soft_spl"),
                      WithInterval(p, r, "suc_diff", 100, 1, true),
                      WithInterval(p, r, "epp_diff", 100, 1, true), r[only_a] + " / " + r[only_b],
                      r[mc].empty() ? "" : Format("%.3f", Number(r[mc], p.where))});
  }
  return t;
}

// An error row's failure_reason as "error: ..." (rows before the failure
// taxonomy carried the bare message).
std::string ErrorText(const std::string& reason) {
  return reason.rfind("error", 0) == 0 ? reason : "error: " + reason;
}

// Configuration name -> its oracles ("rooms", "detector+rooms"), from summary.csv's privileged column.
std::map<std::string, std::string> PrivilegedConfigs(const Csv& summary) {
  std::map<std::string, std::string> out;
  const int config = summary.Need("config"), privileged = summary.Column("privileged");
  if (privileged < 0) return out;
  for (const auto& r : summary.rows) {
    if (!r[privileged].empty()) out[r[config]] = r[privileged];
  }
  return out;
}

// Marks the upper bounds in a table whose column `column` names configurations.
void MarkPrivileged(Table& t, const std::map<std::string, std::string>& privileged, size_t column = 0) {
  for (auto& r : t.rows) {
    const auto it = r.size() > column ? privileged.find(r[column]) : privileged.end();
    if (it != privileged.end()) r[column] += " [privileged: " + it->second + "]";
  }
}

Table FromText(const TextTable& x) {
  Table t{x.header, x.rows, std::vector<bool>(x.header.size(), true)};
  t.numeric[0] = false;
  return t;
}

// Per configuration: the slowest row (all parts, from timing.csv), and how the
// episodes ended (stop reasons; "step budget spent"; errors).
Table WorstCases(const Csv& episodes, const Csv* timing) {
  Table t{{"configuration", "episodes", "slowest episode", "its seconds (sim + agent)", "of it planning", "how episodes ended"},
          {},
          {false, true, false, true, true, false}};
  const int config = episodes.Need("config"), stop = episodes.Need("stop_reason"), failure = episodes.Need("failure_reason");
  const int called = episodes.Need("called_stop");
  std::vector<std::string> order;
  std::map<std::string, std::map<std::string, int>> ends;
  std::map<std::string, int> count;
  for (const auto& r : episodes.rows) {
    if (!count.count(r[config])) order.push_back(r[config]);
    ++count[r[config]];
    std::string why = IsErrorReason(r[failure]) ? ErrorText(r[failure])
                      : r[called] == "1"         ? (r[stop].empty() ? "stopped" : r[stop])
                                                 : "step budget spent";
    ++ends[r[config]][why];
  }
  std::map<std::string, std::pair<double, std::string>> slowest;
  std::map<std::string, double> slowest_planning;
  if (timing) {
    const int tc = timing->Need("config"), te = timing->Need("episode_id"), plan = timing->Need("planning_s");
    for (const auto& r : timing->rows) {
      double total = 0.0;
      for (const char* part : {"physics_s", "render_s", "detect_s", "agent_s"}) {
        const int c = timing->Column(part);
        if (c >= 0 && !r[c].empty()) total += Number(r[c], timing->where);
      }
      auto& best = slowest[r[tc]];
      if (total > best.first) {
        best = {total, r[te]};
        slowest_planning[r[tc]] = Number(r[plan], timing->where);
      }
    }
  }
  for (const std::string& c : order) {
    std::vector<std::pair<int, std::string>> sorted;
    for (const auto& [why, k] : ends[c]) sorted.push_back({-k, why});
    std::sort(sorted.begin(), sorted.end());
    std::string text;
    for (const auto& [k, why] : sorted) text += (text.empty() ? "" : "; ") + why + " " + std::to_string(-k);
    const auto s = slowest.find(c);
    t.rows.push_back({c, std::to_string(count[c]), s == slowest.end() ? "" : s->second.second,
                      s == slowest.end() ? "" : Format("%.2f", s->second.first),
                      s == slowest.end() ? "" : Format("%.2f", slowest_planning[c]), text});
  }
  return t;
}

Table EpisodeTable(const Csv& e) {
  Table t{{"configuration", "episode", "target", "d0 m", "success", "SPL", "SoftSPL", "DTG m", "steps", "collisions",
           "forward share %", "end"},
          {},
          {false, false, false, true, true, true, true, true, true, true, true, false}};
  const int config = e.Need("config"), id = e.Need("episode_id"), target = e.Need("target"), d0 = e.Need("d0");
  const int success = e.Need("success"), spl = e.Need("spl"), soft = e.Need("soft_spl"), dtg = e.Need("dtg");
  const int steps = e.Need("steps"), coll = e.Need("collisions"), stop = e.Need("stop_reason"), fail = e.Need("failure_reason");
  const int called = e.Need("called_stop"), fwd = e.Column("forward_steps");
  for (const auto& r : e.rows) {
    const double n = Number(r[steps], e.where);
    const std::string share = fwd < 0 || n <= 0 ? "" : Format("%.1f", 100.0 * Number(r[fwd], e.where) / n);
    std::string end = IsErrorReason(r[fail]) ? ErrorText(r[fail]) : r[called] == "1" ? r[stop] : "step budget spent";
    if (!r[fail].empty() && !IsErrorReason(r[fail])) end += " (" + r[fail] + ")";
    t.rows.push_back({r[config], r[id], r[target], Format("%.1f", Number(r[d0], e.where)), r[success],
                      Format("%.3f", Number(r[spl], e.where)), Format("%.3f", Number(r[soft], e.where)),
                      Format("%.2f", Number(r[dtg], e.where)), r[steps], r[coll], share, end});
  }
  return t;
}

// The poses of every row of trajectories.jsonl.
std::map<RowKey, std::vector<cv::Point2d>> ReadTrajectories(const fs::path& path) {
  std::map<RowKey, std::vector<cv::Point2d>> out;
  if (!fs::exists(path)) return out;
  std::istringstream in(scenes::ReadFile(path.string()));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      std::vector<cv::Point2d>& poses = out[{j.at("config").get<std::string>(), j.at("episode_id").get<std::string>()}];
      for (const auto& p : j.at("poses")) poses.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
    } catch (const nlohmann::json::exception& e) {
      throw FormatError(path.string() + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return out;
}

// The houses' layouts, read from the scene sidecars once each.
class Houses {
 public:
  Houses(std::string folder) : folder_(std::move(folder)) {}
  const scenes::Layout* Get(const std::string& scene) {
    auto it = layouts_.find(scene);
    if (it != layouts_.end()) return it->second.get();
    std::unique_ptr<scenes::Layout> layout;
    const fs::path path = fs::path(folder_) / scene;
    if (fs::exists(path)) {
      const nlohmann::json j = nlohmann::json::parse(scenes::ReadFile(path.string()), nullptr, false);
      if (!j.is_discarded() && j.contains("layout")) {
        layout = std::make_unique<scenes::Layout>(scenes::LayoutFromJson(j.at("layout"), path.string() + " (layout)"));
      }
    }
    if (!layout) missing_.insert(path.string());
    return (layouts_[scene] = std::move(layout)).get();
  }
  const std::set<std::string>& missing() const { return missing_; }

 private:
  std::string folder_;
  std::map<std::string, std::unique_ptr<scenes::Layout>> layouts_;
  std::set<std::string> missing_;
};

std::vector<unsigned char> Png(const cv::Mat& img, const std::string& what) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", img, bytes)) throw IoError(what + ": PNG encoding failed");
  return bytes;
}

// The inline SVG of a plot: the file without its XML prolog.
std::string InlineSvg(const fs::path& path) {
  const std::string text = scenes::ReadFile(path.string());
  const size_t at = text.find("<svg");
  if (at == std::string::npos) throw FormatError(path.string() + ": no <svg> element");
  return text.substr(at);
}

const char* kStyle = R"(body{font-family:sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:13px}
th,td{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}
td.num{text-align:right;font-variant-numeric:tabular-nums}
th{background:#eef;cursor:pointer;user-select:none}
th[data-type=none]{cursor:default}
th.asc::after{content:" \25B2"}th.desc::after{content:" \25BC"}
img.traj{width:360px;height:auto}
.plot svg{max-width:100%;height:auto}
code{background:#f4f4f4;padding:0 3px})";

// Sorting on a header click (numbers as numbers, the interval's mean first);
// errors are recorded on <body> and ready is set when the script has run.
const char* kErrorScript = R"(window.zsnErrors=[];
window.addEventListener('error',function(e){window.zsnErrors.push(String(e.message));document.documentElement.setAttribute('data-errors',window.zsnErrors.join(' | '));});)";

const char* kScript = R"((function(){
function key(td,type){var t=td?td.textContent.trim():'';if(type!=='number')return t.toLowerCase();var v=parseFloat(t);return isNaN(v)?-Infinity:v;}
document.querySelectorAll('table.sortable').forEach(function(table){
  var heads=table.querySelectorAll('th');
  heads.forEach(function(th,i){
    var type=th.getAttribute('data-type');if(type==='none')return;
    th.addEventListener('click',function(){
      var asc=!th.classList.contains('asc');
      heads.forEach(function(h){h.classList.remove('asc','desc');});
      th.classList.add(asc?'asc':'desc');
      var body=table.tBodies[0];var rows=Array.prototype.slice.call(body.rows);
      rows.sort(function(a,b){var x=key(a.cells[i],type),y=key(b.cells[i],type);return (x<y?-1:x>y?1:0)*(asc?1:-1);});
      rows.forEach(function(r){body.appendChild(r);});
    });
  });
});
document.body.setAttribute('data-ready','1');
})();)";

// The paper's tables beside ours (the rows whose configuration names the
// tables file lists), and one sentence per ordering of the paper: reproduced
// when our means are in its order, with the paired differences of each
// neighbouring pair (bootstrap 95% intervals over the episodes both ran).
struct PaperSection {
  std::vector<std::pair<std::string, Table>> tables;  // title, table
  std::vector<std::string> orderings;
};

PaperSection PaperTables(const nlohmann::json& paper, const Csv& summary, const std::string& episodes_text,
                         const std::string& episodes_where, uint64_t seed) {
  PaperSection out;
  std::map<std::string, std::vector<std::string>> ours;  // configuration -> its "all" row
  const int config = summary.Need("config"), target = summary.Need("target");
  for (const auto& r : summary.rows) {
    if (r[target] == "all") ours[r[config]] = r;
  }
  const auto scores = ReadScores(episodes_text, episodes_where);
  auto title_of = [](const std::string& m) {
    return m == "sr" ? std::string("SR %") : m == "spl" ? std::string("SPL %") : m == "suc" ? std::string("SUC %") : std::string("EPP %");
  };
  try {
    for (const auto& t : paper.at("tables")) {
      Table table;
      table.header = {"row", "configuration"};
      table.numeric = {false, false};
      const std::vector<std::string> metrics = t.at("metrics").get<std::vector<std::string>>();
      const std::vector<std::string> datasets = t.at("datasets").get<std::vector<std::string>>();
      for (const std::string& m : metrics) {
        table.header.push_back(title_of(m) + " here");
        table.numeric.push_back(true);
        for (const std::string& d : datasets) {
          table.header.push_back(title_of(m) + " paper " + d);
          table.numeric.push_back(true);
        }
      }
      int present = 0;
      for (const auto& row : t.at("rows")) {
        const std::string c = row.at("config").get<std::string>();
        std::vector<std::string> cells = {row.at("label").get<std::string>(), c};
        const auto it = ours.find(c);
        present += it != ours.end();
        for (const std::string& m : metrics) {
          std::string here = "(not run)";
          if (it != ours.end()) {
            here = m == "suc" || m == "epp" ? (summary.Column(m) >= 0 && !it->second[summary.Column(m)].empty()
                                                   ? Format("%.1f", 100.0 * Number(it->second[summary.Column(m)], summary.where))
                                                   : "")
                                            : WithInterval(summary, it->second, m, 100, 1);
          }
          cells.push_back(here);
          for (const std::string& d : datasets) cells.push_back(Format("%.1f", row.at(d).at(m).get<double>()));
        }
        table.rows.push_back(cells);
      }
      if (present >= 2) out.tables.push_back({t.at("title").get<std::string>(), table});
    }
    for (const auto& o : paper.at("orderings")) {
      const std::string claim = o.at("claim").get<std::string>(), metric = o.at("metric").get<std::string>();
      const std::vector<std::string> cs = o.at("configs").get<std::vector<std::string>>();
      bool all = true;
      for (const std::string& c : cs) all = all && ours.count(c) && scores.count(c);
      if (!all) continue;
      const int col = summary.Need(metric);
      std::vector<double> means;
      bool missing = false;
      for (const std::string& c : cs) {
        const std::string& v = ours[c][col];
        if (v.empty()) missing = true;
        means.push_back(v.empty() ? 0.0 : Number(v, summary.where));
      }
      if (missing) {
        out.orderings.push_back(claim + ": not measured here (no " + metric + " for some of " + cs.front() + "...)");
        continue;
      }
      bool ordered = true;
      std::string diffs;
      int clear = 0, against = 0;
      for (size_t i = 0; i + 1 < cs.size(); ++i) {
        ordered = ordered && means[i] > means[i + 1];
        const PairedComparison pc = ComparePaired(cs[i], scores.at(cs[i]), cs[i + 1], scores.at(cs[i + 1]), seed);
        const std::pair<const MeanInterval*, const Power*> dp =
            metric == "sr"         ? std::make_pair(&pc.sr, &pc.sr_power)
            : metric == "spl"      ? std::make_pair(&pc.spl, &pc.spl_power)
            : metric == "soft_spl" ? std::make_pair(&pc.soft_spl, &pc.soft_spl_power)
            : metric == "suc"      ? std::make_pair(&pc.suc, &pc.suc_power)
            : metric == "epp"      ? std::make_pair(&pc.epp, &pc.epp_power)
                                   : throw FormatError("the paper's tables file: ordering metric '" + metric +
                                                       "' (known: sr, spl, soft_spl, suc, epp)");
        const MeanInterval& d = *dp.first;
        clear += d.n > 0 && d.lo > 0.0;
        // A pair the wrong way round counts against the claim only where the set could have seen the claim's
        // order: its interval lies clear of 0 (below it), or the difference is as large as the detectable one.
        const bool seen_against = d.n > 0 && (d.hi < 0.0 || -d.mean > dp.second->mdd);
        against += means[i] <= means[i + 1] && seen_against;
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s%s - %s %+.1f [%+.1f, %+.1f] pts (n %d, %d houses; detectable %.1f)",
                      diffs.empty() ? "" : "; ", cs[i].c_str(), cs[i + 1].c_str(), 100.0 * d.mean, 100.0 * d.lo,
                      100.0 * d.hi, d.n, pc.houses, 100.0 * dp.second->mdd);
        diffs += buf;
      }
      std::string means_text;
      for (size_t i = 0; i < cs.size(); ++i) {
        means_text += (i ? ", " : "") + cs[i] + " " + Format("%.1f", 100.0 * means[i]);
      }
      const int pairs = static_cast<int>(cs.size()) - 1;
      std::string verdict = ordered ? (clear == pairs ? "reproduced" : "reproduced in the means, not clearly (a paired interval includes 0)")
                            : against > 0 ? "not reproduced"
                                          : "cannot tell (out of order in the means, but each such difference is inside what "
                                            "the set could detect)";
      out.orderings.push_back(claim + " (" + metric + "): " + verdict + ". Means " + means_text + "; paired " + diffs + ".");
    }
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(std::string("the paper's tables file: ") + e.what());
  }
  return out;
}

}  // namespace

const char* const kFailuresText =
    "One reason for every failed episode (failure_reason; the list and its meanings in docs/metrics.md), judged by "
    "the ground truth: a detection is true when a real target instance lies under most of its mask.";
const char* const kApproachText =
    "What the agent did once a real target instance had been detected. Distances and paths are means over the "
    "successes with a true detection: the robot's geodesic distance to the goal at that detection, the path it walked "
    "after it, and the difference (the walk beyond the shortest); the share of steps counts every episode.";

// A section of the report from the files controls.h writes: its title, a
// paragraph, tables (with their subtitles) and plots.
struct Section {
  std::string title, text;
  std::vector<std::pair<std::string, Table>> tables;
  std::vector<fs::path> plots;  // SVGs (the PNG beside each for report.md)
};

Section MakeSection(std::string title, std::string text) {
  Section s;
  s.title = std::move(title);
  s.text = std::move(text);
  return s;
}

std::vector<Section> ControlSections(const fs::path& dir) {
  std::vector<Section> out;
  if (fs::exists(dir / "upper_bounds.csv")) {
    Section s = MakeSection("Upper bounds (privileged)",
              "Configurations given ground truth (benchmark/harness/oracles.h: rooms, seen-rooms, unseen-rooms, detector): upper "
              "bounds, not agents. Each beside the configuration it bounds and the reference, as paired differences "
              "(points; 95% bootstrap intervals over houses; \"cannot tell\" below the minimum detectable difference).");
    s.tables.push_back({"", FromText(UpperBoundsTable(ReadCsv(dir / "upper_bounds.csv")))});
    out.push_back(std::move(s));
  }
  if (fs::exists(dir / "sweeps.csv")) {
    const Csv t = ReadCsv(dir / "sweeps.csv");
    Section s = MakeSection("Sweeps",
              "Each swept configuration at each value of the swept setting (suite [[sweep]]); a value the "
              "configuration has already is the configuration itself, and a house_rooms point is its rows in the "
              "houses with that many rooms. Means with 95% bootstrap intervals over houses.");
    Table table;
    table.header = {"setting", "swept", "value", "rows of", "n", "houses", "SR %", "SPL %", "SoftSPL %"};
    table.numeric = {false, false, false, false, true, true, true, true, true};
    const int param = t.Need("param"), base = t.Need("base"), value = t.Need("value"), config = t.Need("config");
    const int n = t.Need("n"), houses = t.Need("houses"), privileged = t.Column("privileged");
    for (const auto& r : t.rows) {
      const std::string mark = privileged >= 0 && r[privileged] == "1" ? " [privileged]" : "";
      table.rows.push_back({r[param], r[base], r[value], r[config] + mark, r[n], r[houses], WithInterval(t, r, "sr", 100, 1),
                            WithInterval(t, r, "spl", 100, 1), WithInterval(t, r, "soft_spl", 100, 1)});
    }
    s.tables.push_back({"", table});
    // The plots of the swept settings of this folder (plots.h names them), not any older ones.
    for (const auto& r : t.rows) {
      const fs::path svg = dir / "plots" / (SweepPlotName(r[param]) + ".svg");
      if (fs::exists(svg) && std::find(s.plots.begin(), s.plots.end(), svg) == s.plots.end()) s.plots.push_back(svg);
    }
    out.push_back(std::move(s));
  }
  if (fs::exists(dir / "breakdown.csv")) {
    const Csv t = ReadCsv(dir / "breakdown.csv");
    Section s = MakeSection("Where the difference lies",
              "Paired differences within groups of episodes (points; 95% bootstrap intervals over the group's houses): "
              "by the start's geodesic d0, the house's number of rooms, the rooms between the start and the target on "
              "the door graph (0: the target is in the start's room), the target category and its instances in the "
              "house. Small groups have wide intervals; `zsonbench compare RESULTS A B` gives any pair.");
    const int config = t.Need("config"), ref = t.Need("reference");
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const auto& r : t.rows) {
      if (std::find(pairs.begin(), pairs.end(), std::make_pair(r[config], r[ref])) == pairs.end()) pairs.push_back({r[config], r[ref]});
    }
    for (const auto& [a, b] : pairs) s.tables.push_back({a + " minus " + b, FromText(BreakdownTable(t, a, b))});
    out.push_back(std::move(s));
  }
  return out;
}

std::string SectionsMarkdown(const std::vector<Section>& sections) {
  std::string md;
  for (const Section& s : sections) {
    md += "## " + s.title + "\n\n" + s.text + "\n\n";
    for (const auto& [title, table] : s.tables) md += (title.empty() ? "" : "### " + title + "\n\n") + Markdown(table) + "\n";
    for (const fs::path& p : s.plots) md += "![" + p.stem().string() + "](plots/" + p.stem().string() + ".png)\n\n";
  }
  return md;
}

std::string SectionsHtml(const std::vector<Section>& sections) {
  std::string h;
  int k = 0;
  for (const Section& s : sections) {
    h += "<h2>" + Escape(s.title) + "</h2><p>" + Escape(s.text) + "</p>\n";
    for (const auto& [title, table] : s.tables) {
      h += (title.empty() ? "" : "<h3>" + Escape(title) + "</h3>\n") + Html(table, "control" + std::to_string(k++));
    }
    for (const fs::path& p : s.plots) h += "<div class=\"plot\">" + InlineSvg(p) + "</div>\n";
  }
  return h;
}

namespace {

// What the report is made from: run.json (and its suite's name and data set)
// and the results folder's tables (paired.csv and timing.csv where there).
struct ReportInputs {
  nlohmann::json run, suite;
  std::string name, dataset;
  Csv summary, episodes;
  std::optional<Csv> paired, timing;
};

// The files of the results folder `dir` the report reads, or why it cannot be made.
ReportInputs ReadReportInputs(const fs::path& dir, const std::string& results_dir) {
  const fs::path run_path = dir / "run.json";
  if (!fs::exists(run_path)) throw Error(results_dir + ": no run.json (not a results folder of zsonbench run)");
  if (!fs::exists(dir / "summary.csv") || !fs::exists(dir / "episodes.csv")) {
    throw Error(results_dir + ": no summary.csv or episodes.csv (the run has not finished: zsonbench run resumes it)");
  }
  ReportInputs in;
  try {
    in.run = nlohmann::json::parse(scenes::ReadFile(run_path.string()));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(run_path.string() + ": " + e.what());
  }
  in.suite = in.run.value("suite", nlohmann::json::object());
  in.name = in.suite.value("name", dir.filename().string());
  in.dataset = in.suite.value("dataset", "");
  in.summary = ReadCsv(dir / "summary.csv");
  in.episodes = ReadCsv(dir / "episodes.csv");
  if (fs::exists(dir / "paired.csv")) in.paired = ReadCsv(dir / "paired.csv");
  if (fs::exists(dir / "timing.csv")) in.timing = ReadCsv(dir / "timing.csv");
  return in;
}

// The plots the report shows, drawn first where missing (a note to `notes`
// where they cannot be).
std::vector<fs::path> ReportPlots(const fs::path& dir, const std::string& results_dir, std::vector<std::string>& notes) {
  // Plots: drawn when missing.
  bool sweep_plots = false;
  if (fs::exists(dir / "plots")) {
    for (const auto& e : fs::directory_iterator(dir / "plots")) sweep_plots = sweep_plots || e.path().filename().string().rfind("sweep_", 0) == 0;
  }
  if (!fs::exists(dir / "plots" / "sr_spl.svg") || (fs::exists(dir / "sweeps.csv") && !sweep_plots)) {
    const PlotReport p = WritePlots(results_dir);
    if (!p.note.empty()) notes.push_back(p.note);
  }
  std::vector<fs::path> svgs;
  for (const char* plot : {"sr_spl", "spl_d0", "suc_epp"}) {
    if (fs::exists(dir / "plots" / (std::string(plot) + ".svg"))) svgs.push_back(dir / "plots" / (std::string(plot) + ".svg"));
  }
  return svgs;
}

// The report's tables, the upper bounds marked in each.
struct ReportTables {
  std::vector<Section> controls;
  Table summary_table, category_table, worst, episode_table;
  std::optional<Table> paired_table;
  std::vector<ApproachSummary> approach;
  Table failures_table, approach_table;
  PaperSection paper;
};

// The tables of the report from its inputs and the files of `dir`.
ReportTables MakeReportTables(const fs::path& dir, const ReportInputs& in, const ReportOptions& options) {
  ReportTables t;
  t.controls = ControlSections(dir);
  // Every table marks the upper bounds (the summary in its own way).
  const std::map<std::string, std::string> privileged = PrivilegedConfigs(in.summary);
  t.summary_table = SummaryTable(in.summary);
  t.category_table = CategoryTable(in.summary), t.worst = WorstCases(in.episodes, in.timing ? &*in.timing : nullptr);
  t.episode_table = EpisodeTable(in.episodes);
  if (in.paired && !in.paired->rows.empty()) t.paired_table = PairedTable(*in.paired);
  t.approach = SummariseApproach(in.episodes);
  t.failures_table = FromText(FailuresTable(t.approach)), t.approach_table = FromText(ApproachTable(t.approach));
  for (Table* x : {&t.category_table, &t.worst, &t.episode_table, &t.failures_table, &t.approach_table}) MarkPrivileged(*x, privileged);
  if (t.paired_table) MarkPrivileged(*t.paired_table, privileged);
  if (!options.paper_tables.empty()) {
    const std::string path = api::ShippedPath(options.paper_tables);
    nlohmann::json tables;
    try {
      tables = nlohmann::json::parse(scenes::ReadFile(path));
    } catch (const nlohmann::json::exception& e) {
      throw FormatError(path + ": " + e.what());
    }
    const uint64_t seed = in.suite.value("seed", uint64_t{0}) + 11;  // the bootstrap seed paired.csv used
    t.paper = PaperTables(tables, in.summary, scenes::ReadFile((dir / "episodes.csv").string()), (dir / "episodes.csv").string(), seed);
  }
  return t;
}

// The trajectory pictures of the rows of episodes.csv: their poses
// (trajectories.jsonl) on their houses' layouts.
struct TrajectoryPictures {
  const Csv& episodes;
  std::map<RowKey, std::vector<cv::Point2d>> trajectories;
  Houses houses;
  int config_col, id_col, scene_col;
  std::vector<std::string> configs;  // in the order of episodes.csv
  std::string common;                // the first episode every configuration ran; empty when none

  // A row's picture; none without its poses or its house's layout.
  std::optional<cv::Mat> Of(const std::vector<std::string>& row) {
    const auto t = trajectories.find({row[config_col], row[id_col]});
    if (t == trajectories.end() || t->second.empty()) return std::nullopt;
    const scenes::Layout* layout = houses.Get(row[scene_col]);
    if (!layout) return std::nullopt;
    return TrajectoryPicture(*layout, episodes.header, row, t->second, nullptr, SightingMarks(episodes.header, row));
  }
};

// The trajectory pictures of the results folder `dir`, whose houses are
// those of its data set.
TrajectoryPictures ReadTrajectoryPictures(const fs::path& dir, const ReportInputs& in, const ReportOptions& options) {
  // Trajectory pictures: one per configuration on the first episode every
  // configuration ran (report.md), and one per row in the page.
  auto trajectories = ReadTrajectories(dir / "trajectories.jsonl");
  const std::string cache = options.cache_dir.empty() ? scenes::DefaultCacheDir() : options.cache_dir;
  Houses houses(in.dataset.empty() ? std::string() : scenes::DatasetFolder(in.dataset, cache));
  const int config_col = in.episodes.Need("config"), id_col = in.episodes.Need("episode_id"), scene_col = in.episodes.Need("scene");
  std::vector<std::string> configs;
  std::map<std::string, std::set<std::string>> ran;
  for (const auto& r : in.episodes.rows) {
    if (!ran.count(r[config_col])) configs.push_back(r[config_col]);
    ran[r[config_col]].insert(r[id_col]);
  }
  std::string common;
  for (const auto& r : in.episodes.rows) {
    bool all = true;
    for (const std::string& c : configs) all = all && ran[c].count(r[id_col]);
    if (all) {
      common = r[id_col];
      break;
    }
  }
  return TrajectoryPictures{in.episodes, std::move(trajectories), std::move(houses), config_col, id_col, scene_col,
                            std::move(configs), std::move(common)};
}

// report.md's pictures: one per configuration on the episode every one ran,
// written under report/; their (configuration, relative path).
std::vector<std::pair<std::string, std::string>> WriteCommonPictures(const fs::path& dir, TrajectoryPictures& p,
                                                                     ReportFiles& files, std::vector<std::string>& notes) {
  std::vector<std::pair<std::string, std::string>> md_pictures;  // (configuration, relative path)
  if (p.trajectories.empty()) notes.push_back("no trajectory pictures: the folder has no trajectories.jsonl");
  if (!p.common.empty()) {
    for (const auto& r : p.episodes.rows) {
      if (r[p.id_col] != p.common) continue;
      const std::optional<cv::Mat> img = p.Of(r);
      if (!img) continue;
      fs::create_directories(dir / "report");
      const std::string rel = "report/" + SafeName(r[p.config_col]) + "__" + SafeName(p.common) + ".png";
      const std::vector<unsigned char> png = Png(*img, rel);
      scenes::WriteFileAtomic((dir / rel).string(), std::string(png.begin(), png.end()));
      files.pictures.push_back((dir / rel).string());
      md_pictures.push_back({r[p.config_col], rel});
    }
  }
  return md_pictures;
}

// report.md's text; the note of houses without scene files to `notes`.
std::string ReportMarkdown(const std::string& results_dir, const ReportInputs& in, const ReportTables& t,
                           const std::vector<fs::path>& svgs, const TrajectoryPictures& p,
                           const std::vector<std::pair<std::string, std::string>>& md_pictures,
                           std::vector<std::string>& notes) {
  std::string md = "# Results: " + in.name + "\n\n";
  md += "Made by `zsonbench report " + results_dir + "` from the files of the folder. Data set `" + in.dataset + "`, " +
        std::to_string(in.episodes.rows.size()) + " rows, " + std::to_string(p.configs.size()) + " configurations; revision `" +
        in.run.value("git_revision", std::string("?")) + "`, " + std::to_string(in.run.value("workers", 0)) + " workers on `" +
        in.run.value("host", std::string("?")) + "`.\n\n";
  md += "## Summary\n\nMeans with 95% bootstrap intervals over houses (the episodes of a house resampled together); SUC and EPP "
        "for policies that keep a room map.\n\n" +
        Markdown(t.summary_table) + "\n";
  if (t.paired_table) {
    md += "## Paired differences\n\nEach configuration minus the reference on the episodes both ran (percentage points; "
          "paired bootstrap 95% intervals over houses; McNemar's exact test on success as a second opinion). \"Can it "
          "tell\": \"differs\" where the interval lies clear of 0, else \"cannot tell\" with the minimum detectable "
          "difference (80% power at the 5% level, from the observed discordance and the clustering by house): a true "
          "difference below it would often go unseen, so a tie there is no evidence of no effect.\n\n" +
          Markdown(*t.paired_table) + "\n";
  }
  if (!t.paper.tables.empty()) {
    md += "## Beside the paper\n\nOur rows (95% bootstrap intervals) beside the paper's (its HM3D and MP3D numbers; " +
          std::string("benchmark/paper/tables.json). The houses, sensor, detector and models differ (docs/), so the ") +
          "orderings are what can reproduce, not the numbers.\n\n";
    for (const auto& [title, table] : t.paper.tables) md += "### " + title + "\n\n" + Markdown(table) + "\n";
    if (!t.paper.orderings.empty()) {
      md += "### The paper's orderings\n\n";
      for (const std::string& o : t.paper.orderings) md += "- " + o + "\n";
      md += "\n";
    }
  }
  md += SectionsMarkdown(t.controls);
  md += "## Worst cases\n\n" + Markdown(t.worst) + "\n";
  if (!t.approach.empty()) {
    md += std::string("## Why episodes failed\n\n") + kFailuresText + "\n\n" + Markdown(t.failures_table) + "\n";
    md += std::string("## After the target is seen\n\n") + kApproachText + "\n\n" + Markdown(t.approach_table) + "\n";
  }
  md += "## Per target category\n\n" + Markdown(t.category_table) + "\n";
  if (!svgs.empty()) {
    md += "## Plots\n\n";
    for (const fs::path& s : svgs) md += "![" + s.stem().string() + "](plots/" + s.stem().string() + ".png)\n\n";
  }
  if (!md_pictures.empty()) {
    md += "## Trajectories on episode " + p.common + "\n\n";
    for (const auto& [c, rel] : md_pictures) md += "**" + c + "**\n\n![" + c + "](" + rel + ")\n\n";
  }
  if (!p.houses.missing().empty()) {
    notes.push_back("no trajectory pictures for the rows of " + std::to_string(p.houses.missing().size()) +
                    " houses whose scene files are not here (first: " + *p.houses.missing().begin() +
                    "; make them with zsonbench scenes build " + in.dataset + ")");
  }
  for (const std::string& n : notes) md += "_" + n + "_\n\n";
  return md;
}

// The page's trajectory cell of each row of episodes.csv (a JPEG inline, at
// most options.max_pictures of them); the count embedded to `files`.
std::vector<std::string> EpisodeCells(TrajectoryPictures& p, const ReportOptions& options, ReportFiles& files) {
  std::vector<std::string> cells;
  int embedded = 0;
  for (const auto& r : p.episodes.rows) {
    std::string cell;
    if (embedded < options.max_pictures) {
      if (std::optional<cv::Mat> img = p.Of(r)) {
        if (options.thumbnail_width > 0 && img->cols > options.thumbnail_width * 2) {
          const double f = 2.0 * options.thumbnail_width / img->cols;  // twice the shown width: sharp when enlarged
          cv::resize(*img, *img, cv::Size(), f, f, cv::INTER_AREA);
        }
        std::vector<unsigned char> jpeg;
        if (!cv::imencode(".jpg", *img, jpeg, {cv::IMWRITE_JPEG_QUALITY, 80})) throw IoError(r[p.id_col] + ": JPEG encoding failed");
        cell = "<img class=\"traj\" loading=\"lazy\" alt=\"trajectory of " + Escape(r[p.config_col] + " " + r[p.id_col]) +
               "\" src=\"data:image/jpeg;base64," + agent::reasoning::Base64(jpeg) + "\">";
        ++embedded;
      }
    } else if (embedded == options.max_pictures) {
      cell = "(picture left out: at most " + std::to_string(options.max_pictures) + ")";
    }
    cells.push_back(cell);
  }
  files.embedded_pictures = embedded;
  return cells;
}

// report.html: the page with the tables, the plots inline and the episodes
// with their pictures.
std::string ReportHtml(const ReportInputs& in, const ReportTables& t, const std::vector<fs::path>& svgs,
                       TrajectoryPictures& p, const std::vector<std::string>& notes, const ReportOptions& options,
                       ReportFiles& files) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + Escape(in.name) +
                  " - zsonbench report</title><style>" + kStyle + "</style><script>" + kErrorScript +
                  "</script></head><body>\n";
  h += "<h1>Results: " + Escape(in.name) + "</h1>\n<p>Data set <code>" + Escape(in.dataset) + "</code>, " +
       std::to_string(in.episodes.rows.size()) + " rows, " + std::to_string(p.configs.size()) + " configurations; revision <code>" +
       Escape(in.run.value("git_revision", std::string("?"))) + "</code>, " + std::to_string(in.run.value("workers", 0)) +
       " workers. Click a column's title to sort.</p>\n";
  h += "<h2>Summary</h2><p>Means with 95% bootstrap intervals over houses.</p>\n" + Html(t.summary_table, "summary");
  if (t.paired_table) {
    h += "<h2>Paired differences</h2><p>Each configuration minus the reference on the episodes both ran (percentage "
         "points; paired bootstrap 95% intervals over houses; McNemar's exact test on success; \"cannot tell\" below the "
         "minimum detectable difference, 80% power at the 5% level).</p>\n" +
         Html(*t.paired_table, "paired");
  }
  if (!t.paper.tables.empty()) {
    h += "<h2>Beside the paper</h2><p>Our rows (95% bootstrap intervals) beside the paper's HM3D and MP3D numbers; the "
         "houses, sensor, detector and models differ, so the orderings are what can reproduce.</p>\n";
    int k = 0;
    for (const auto& [title, table] : t.paper.tables) h += "<h3>" + Escape(title) + "</h3>\n" + Html(table, "paper" + std::to_string(k++));
    if (!t.paper.orderings.empty()) {
      h += "<h3>The paper's orderings</h3><ul>\n";
      for (const std::string& o : t.paper.orderings) h += "<li>" + Escape(o) + "</li>\n";
      h += "</ul>\n";
    }
  }
  h += SectionsHtml(t.controls);
  h += "<h2>Worst cases</h2>\n" + Html(t.worst, "worst");
  if (!t.approach.empty()) {
    h += "<h2>Why episodes failed</h2><p>" + Escape(kFailuresText) + "</p>\n" + Html(t.failures_table, "failures");
    h += "<h2>After the target is seen</h2><p>" + Escape(kApproachText) + "</p>\n" + Html(t.approach_table, "approach");
  }
  h += "<h2>Per target category</h2>\n" + Html(t.category_table, "categories");
  if (!svgs.empty()) {
    h += "<h2>Plots</h2>\n";
    for (const fs::path& s : svgs) h += "<div class=\"plot\">" + InlineSvg(s) + "</div>\n";
  }
  const std::vector<std::string> cells = EpisodeCells(p, options, files);
  h += "<h2>Episodes</h2>\n" + Html(t.episode_table, "episodes", cells, "trajectory");
  for (const std::string& n : notes) h += "<p><em>" + Escape(n) + "</em></p>\n";
  h += "<script>" + std::string(kScript) + "</script>\n</body></html>\n";
  return h;
}

}  // namespace

ReportFiles WriteReport(const std::string& results_dir, const ReportOptions& options) {
  const fs::path dir(results_dir);
  const ReportInputs in = ReadReportInputs(dir, results_dir);

  ReportFiles files;
  std::vector<std::string> notes;
  const std::vector<fs::path> svgs = ReportPlots(dir, results_dir, notes);

  const ReportTables t = MakeReportTables(dir, in, options);

  TrajectoryPictures p = ReadTrajectoryPictures(dir, in, options);
  const std::vector<std::pair<std::string, std::string>> md_pictures = WriteCommonPictures(dir, p, files, notes);

  const std::string md = ReportMarkdown(results_dir, in, t, svgs, p, md_pictures, notes);
  files.markdown = (dir / "report.md").string();
  scenes::WriteFileAtomic(files.markdown, md);

  if (options.html) {
    const std::string h = ReportHtml(in, t, svgs, p, notes, options, files);
    files.html = (dir / "report.html").string();
    scenes::WriteFileAtomic(files.html, h);
  }
  for (const std::string& n : notes) files.note += (files.note.empty() ? "" : "; ") + n;
  return files;
}

}  // namespace zsn::bench
