// Judging inpainters on held-out plans: for each plan, observation masks from
// simulated exploration (observed share of the house drawn stratified between
// min_fraction and max_fraction), and for each inpainter the accuracy over the
// unobserved floor cells (cells whose true class is a room type) and EPP, the
// correctly predicted unobserved floor area over the observed floor area.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "agent/diffusion/inpainter.h"
#include "agent/diffusion/observation.h"

namespace zsn::agent::diffusion {

struct EvalOptions {
  int masks_per_plan = 2;
  double min_fraction = 0.2;
  double max_fraction = 0.6;
  uint64_t seed = 0;
  ExploreOptions explore;
};

inline constexpr int kFractionBins = 4;  // observed share 20-30, 30-40, 40-50, 50-60+ %

struct CaseResult {
  std::string plan;
  double target = 0.0, fraction = 0.0;  // asked and reached observed share
  int unknown_floor = 0, observed_floor = 0;
  std::vector<int> correct;  // per method
};

struct MethodScore {
  std::string name;
  double accuracy = 0.0;          // mean over cases of the per-case accuracy
  double accuracy_lo = 0.0, accuracy_hi = 0.0;  // 95% bootstrap interval over cases
  double pooled_accuracy = 0.0;   // all unobserved floor cells together
  double epp = 0.0;               // mean over cases
  std::array<double, kFractionBins> by_fraction{};  // mean accuracy per observed-share bin (NaN if empty)
  double seconds_per_case = 0.0;
};

struct EvalReport {
  int plans = 0;
  std::vector<CaseResult> cases;
  std::vector<MethodScore> methods;
  std::array<int, kFractionBins> cases_by_fraction{};
};

using EvalProgress = std::function<void(int done, int total)>;

EvalReport EvaluateInpainters(const std::vector<PlanGrid>& plans, const std::vector<const Inpainter*>& methods,
                              const EvalOptions& options, const EvalProgress& progress = {});

// Paired 95% bootstrap interval of mean(a - b) over cases (per-case accuracies
// of methods a and b in the report).
std::pair<double, double> PairedDifference(const EvalReport& report, int a, int b, uint64_t seed = 0);

int FractionBin(double fraction);

}  // namespace zsn::agent::diffusion
