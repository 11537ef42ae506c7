#include "benchmark/harness/taxonomy.h"

#include <algorithm>

#include "benchmark/metrics/failure_reasons.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::bench {
namespace {

double ToNumber(const std::string& s, const CsvTable& t, const char* column) {
  return CsvNumber(s, t.where + ": column " + column);
}

std::string Number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6f", v);
  return b;
}

}  // namespace

std::vector<ApproachSummary> SummariseApproach(const CsvTable& t) {
  std::vector<ApproachSummary> out;
  if (t.Column("true_detection_step") < 0) return out;
  const int config = t.Need("config"), success = t.Need("success"), called = t.Need("called_stop");
  const int steps = t.Need("steps"), reason = t.Need("failure_reason");
  const int true_step = t.Need("true_detection_step"), true_dist = t.Need("true_detection_distance");
  const int after_true = t.Need("path_after_true_detection"), after_first = t.Need("path_after_seen");
  std::map<std::string, size_t> index;
  std::map<std::string, std::pair<double, double>> steps_after;  // config -> (steps after, all steps)
  for (const auto& r : t.rows) {
    auto [it, fresh] = index.try_emplace(r[config], out.size());
    if (fresh) out.push_back({r[config]});
    ApproachSummary& s = out[it->second];
    ++s.episodes;
    const bool ok = r[success] == "1";
    s.successes += ok;
    if (!r[reason].empty()) {
      const std::string name = IsErrorReason(r[reason]) ? "error" : r[reason];
      ++s.reasons[name];
      s.false_target_stops += name.rfind("false_target:", 0) == 0;
    } else if (!ok) {
      throw FormatError(t.where + ": a failed row of " + r[config] + " without a failure_reason");
    }
    const double n = ToNumber(r[steps], t, "steps");
    const int seen = static_cast<int>(ToNumber(r[true_step], t, "true_detection_step"));
    steps_after[r[config]].second += n;
    if (seen < 0) continue;
    ++s.truly_seen;
    steps_after[r[config]].first += std::max(0.0, n - seen);
    if (!ok && r[called] == "0" && !IsErrorReason(r[reason])) ++s.out_of_steps_after_true;
    if (ok && !r[true_dist].empty()) {  // empty: the robot off the grid then (no geodesic)
      ++s.successes_seen;
      s.distance_at_true += ToNumber(r[true_dist], t, "true_detection_distance");
      s.path_after_true += ToNumber(r[after_true], t, "path_after_true_detection");
      s.path_after_first += std::max(0.0, ToNumber(r[after_first], t, "path_after_seen"));
    }
  }
  for (ApproachSummary& s : out) {
    if (s.successes_seen > 0) {
      s.distance_at_true /= s.successes_seen;
      s.path_after_true /= s.successes_seen;
      s.path_after_first /= s.successes_seen;
    }
    const auto& [after, all] = steps_after[s.config];
    s.steps_after_true_share = all > 0.0 ? after / all : 0.0;
  }
  return out;
}

std::string FailuresCsv(const std::vector<ApproachSummary>& summaries) {
  std::string csv = "config,reason,episodes,share\n";
  for (const ApproachSummary& s : summaries) {
    for (const FailureReasonInfo& r : FailureReasons()) {
      const auto it = s.reasons.find(std::string(r.name));
      const int k = it == s.reasons.end() ? 0 : it->second;
      csv += scenes::CsvField(s.config) + "," + std::string(r.name) + "," + std::to_string(k) + "," +
             Number(s.episodes > 0 ? static_cast<double>(k) / s.episodes : 0.0) + "\n";
    }
  }
  return csv;
}

std::string ApproachCsv(const std::vector<ApproachSummary>& summaries) {
  std::string csv =
      "config,episodes,successes,truly_seen,out_of_steps_after_true,out_of_steps_after_true_share,false_target_stops,"
      "successes_seen,distance_at_true,path_after_true,path_after_true_excess,path_after_first,steps_after_true_share\n";
  for (const ApproachSummary& s : summaries) {
    csv += scenes::CsvField(s.config) + "," + std::to_string(s.episodes) + "," + std::to_string(s.successes) + "," +
           std::to_string(s.truly_seen) + "," + std::to_string(s.out_of_steps_after_true) + "," +
           Number(s.episodes > 0 ? static_cast<double>(s.out_of_steps_after_true) / s.episodes : 0.0) + "," +
           std::to_string(s.false_target_stops) + "," + std::to_string(s.successes_seen) + "," +
           Number(s.distance_at_true) + "," + Number(s.path_after_true) + "," +
           Number(s.path_after_true - s.distance_at_true) + "," + Number(s.path_after_first) + "," +
           Number(s.steps_after_true_share) + "\n";
  }
  return csv;
}

TextTable FailuresTable(const std::vector<ApproachSummary>& summaries) {
  TextTable t;
  t.header = {"configuration", "episodes", "failed"};
  std::vector<std::string> used;
  for (const FailureReasonInfo& r : FailureReasons()) {
    bool any = false;
    for (const ApproachSummary& s : summaries) any = any || s.reasons.count(std::string(r.name));
    if (any) used.emplace_back(r.name), t.header.emplace_back(r.name);
  }
  for (const ApproachSummary& s : summaries) {
    std::vector<std::string> row = {s.config, std::to_string(s.episodes), std::to_string(s.episodes - s.successes)};
    for (const std::string& r : used) {
      const auto it = s.reasons.find(r);
      row.push_back(std::to_string(it == s.reasons.end() ? 0 : it->second));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

TextTable ApproachTable(const std::vector<ApproachSummary>& summaries) {
  TextTable t;
  t.header = {"configuration", "truly seen", "out of steps after a true detection", "false-target stops",
              "successes seen", "distance at the first true detection m", "path after it m", "excess m",
              "path after the first detection m", "steps after the first true detection %"};
  auto fixed = [](double v, const char* f) {
    char b[32];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  for (const ApproachSummary& s : summaries) {
    const double share = s.episodes > 0 ? 100.0 * s.out_of_steps_after_true / s.episodes : 0.0;
    const bool any = s.successes_seen > 0;
    t.rows.push_back({s.config, std::to_string(s.truly_seen) + " of " + std::to_string(s.episodes),
                      std::to_string(s.out_of_steps_after_true) + " (" + fixed(share, "%.1f") + "%)",
                      std::to_string(s.false_target_stops), std::to_string(s.successes_seen),
                      any ? fixed(s.distance_at_true, "%.2f") : "", any ? fixed(s.path_after_true, "%.2f") : "",
                      any ? fixed(s.path_after_true - s.distance_at_true, "%+.2f") : "",
                      any ? fixed(s.path_after_first, "%.2f") : "", fixed(100.0 * s.steps_after_true_share, "%.1f")});
  }
  return t;
}

}  // namespace zsn::bench
