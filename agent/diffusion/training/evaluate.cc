#include "agent/diffusion/training/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/rng.h"

namespace zsn::agent::diffusion {
namespace {

double Accuracy(const CaseResult& c, size_t m) {
  return static_cast<double>(c.correct[m]) / c.unknown_floor;
}

std::pair<double, double> Bootstrap(const std::vector<double>& v, uint64_t seed) {
  if (v.empty()) return {0.0, 0.0};
  Rng rng(seed);
  std::vector<double> means;
  constexpr int kRounds = 1000;
  for (int r = 0; r < kRounds; ++r) {
    double s = 0.0;
    for (size_t i = 0; i < v.size(); ++i) s += v[static_cast<size_t>(rng.Int(0, static_cast<int>(v.size()) - 1))];
    means.push_back(s / v.size());
  }
  std::sort(means.begin(), means.end());
  return {means[kRounds * 25 / 1000], means[kRounds * 975 / 1000]};
}

}  // namespace

int FractionBin(double f) { return std::clamp(static_cast<int>(std::floor((f - 0.2) * 10.0)), 0, kFractionBins - 1); }

EvalReport EvaluateInpainters(const std::vector<PlanGrid>& plans, const std::vector<const Inpainter*>& methods,
                              const EvalOptions& o, const EvalProgress& progress) {
  if (methods.empty()) throw Error("eval inpaint: no methods");
  if (o.masks_per_plan < 1 || o.min_fraction <= 0 || o.max_fraction >= 1 || o.min_fraction > o.max_fraction) {
    throw Error("eval inpaint: masks per plan >= 1 and 0 < min fraction <= max fraction < 1");
  }
  EvalReport report;
  report.plans = static_cast<int>(plans.size());
  std::vector<double> seconds(methods.size(), 0.0);
  const int total = static_cast<int>(plans.size()) * o.masks_per_plan;
  int done = 0;
  for (size_t p = 0; p < plans.size(); ++p) {
    const PlanGrid& truth = plans[p];
    Rng rng(o.seed * 1000003ULL + p);
    for (int k = 0; k < o.masks_per_plan; ++k) {
      const double target =
          o.min_fraction + (o.max_fraction - o.min_fraction) * (k + rng.Uniform()) / o.masks_per_plan;
      const Observation obs = Explore(truth, target, rng.Next(), o.explore);
      CaseResult c;
      c.plan = truth.name;
      c.target = target;
      c.fraction = obs.fraction;
      for (size_t i = 0; i < truth.cells.size(); ++i) {
        if (!IsRoom(truth.cells[i])) continue;
        (obs.mask[i] ? c.observed_floor : c.unknown_floor) += 1;
      }
      ++done;
      if (c.unknown_floor == 0) {
        if (progress) progress(done, total);
        continue;  // the walk saw every floor cell: nothing to predict
      }
      for (size_t m = 0; m < methods.size(); ++m) {
        const auto t0 = std::chrono::steady_clock::now();
        const RoomPrediction pred = methods[m]->Inpaint(obs.known);
        seconds[m] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        int correct = 0;
        for (size_t i = 0; i < truth.cells.size(); ++i) {
          if (IsRoom(truth.cells[i]) && !obs.mask[i] && pred.Argmax(static_cast<int>(i)) == truth.cells[i]) ++correct;
        }
        c.correct.push_back(correct);
      }
      report.cases.push_back(std::move(c));
      if (progress) progress(done, total);
    }
  }
  for (const CaseResult& c : report.cases) ++report.cases_by_fraction[FractionBin(c.fraction)];
  for (size_t m = 0; m < methods.size(); ++m) {
    MethodScore s;
    s.name = methods[m]->name();
    std::vector<double> acc;
    long correct = 0, cells = 0;
    double epp = 0.0;
    std::array<double, kFractionBins> bin_sum{};
    for (const CaseResult& c : report.cases) {
      acc.push_back(Accuracy(c, m));
      correct += c.correct[m];
      cells += c.unknown_floor;
      epp += c.observed_floor > 0 ? static_cast<double>(c.correct[m]) / c.observed_floor : 0.0;
      bin_sum[FractionBin(c.fraction)] += acc.back();
    }
    const size_t n = report.cases.size();
    if (n > 0) {
      double sum = 0.0;
      for (double a : acc) sum += a;
      s.accuracy = sum / n;
      std::tie(s.accuracy_lo, s.accuracy_hi) = Bootstrap(acc, o.seed + m);
      s.pooled_accuracy = cells > 0 ? static_cast<double>(correct) / cells : 0.0;
      s.epp = epp / n;
      s.seconds_per_case = seconds[m] / n;
    }
    for (int b = 0; b < kFractionBins; ++b) {
      s.by_fraction[b] = report.cases_by_fraction[b] > 0 ? bin_sum[b] / report.cases_by_fraction[b]
                                                         : std::numeric_limits<double>::quiet_NaN();
    }
    report.methods.push_back(s);
  }
  return report;
}

std::pair<double, double> PairedDifference(const EvalReport& report, int a, int b, uint64_t seed) {
  std::vector<double> d;
  for (const CaseResult& c : report.cases) d.push_back(Accuracy(c, a) - Accuracy(c, b));
  return Bootstrap(d, seed);
}

}  // namespace zsn::agent::diffusion
