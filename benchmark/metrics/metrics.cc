#include "benchmark/metrics/metrics.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace zsn::bench {

EpisodeMetrics ComputeMetrics(const EpisodeOutcome& o, double success_distance) {
  EpisodeMetrics m;
  m.dtg = o.final_distance;
  m.success = o.called_stop && std::isfinite(o.final_distance) && o.final_distance < success_distance;
  const double efficiency = o.d0 > 0.0 ? o.d0 / std::max(o.d0, o.path_length) : (o.path_length > 0.0 ? 0.0 : 1.0);
  m.spl = m.success ? efficiency : 0.0;
  const double progress =
      (o.d0 > 0.0 && std::isfinite(o.final_distance)) ? std::max(0.0, 1.0 - o.final_distance / o.d0) : 0.0;
  m.soft_spl = progress * efficiency;
  return m;
}

MeanInterval BootstrapMean(const std::vector<double>& values, uint64_t seed, int resamples) {
  MeanInterval r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) return r;
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / values.size();
  Rng rng(seed);
  std::vector<double> means;
  means.reserve(resamples);
  const int n = static_cast<int>(values.size());
  for (int b = 0; b < resamples; ++b) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += values[static_cast<size_t>(rng.Int(0, n - 1))];
    means.push_back(s / n);
  }
  std::sort(means.begin(), means.end());
  r.lo = means[static_cast<size_t>(0.025 * (resamples - 1))];
  r.hi = means[static_cast<size_t>(0.975 * (resamples - 1))];
  return r;
}

McNemar ExactMcNemar(int a_only, int b_only) {
  McNemar m;
  m.a_only = a_only;
  m.b_only = b_only;
  const int n = a_only + b_only;
  if (n == 0) return m;
  // P[X <= k] with log-space binomial terms (n may be in the thousands).
  const int k = std::min(a_only, b_only);
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  }
  m.p = std::min(1.0, 2.0 * tail);
  return m;
}

}  // namespace zsn::bench
