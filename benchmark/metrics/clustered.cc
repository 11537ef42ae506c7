#include "benchmark/metrics/clustered.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "sim/api/error.h"
#include "sim/api/rng.h"

namespace zsn::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Per cluster, in order of first appearance: the sum of its values and their count.
struct Clusters {
  std::vector<double> sum;
  std::vector<int> count;
};

Clusters Group(const std::vector<double>& values, const std::vector<std::string>& clusters) {
  ZSN_CHECK(values.size() == clusters.size());
  Clusters g;
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < values.size(); ++i) {
    auto [it, inserted] = index.emplace(clusters[i], g.sum.size());
    if (inserted) {
      g.sum.push_back(0.0);
      g.count.push_back(0);
    }
    g.sum[it->second] += values[i];
    ++g.count[it->second];
  }
  return g;
}

}  // namespace

MeanInterval ClusterBootstrapMean(const std::vector<double>& values, const std::vector<std::string>& clusters,
                                  uint64_t seed, int resamples) {
  MeanInterval r;
  r.n = static_cast<int>(values.size());
  if (values.empty()) return r;
  double total = 0.0;
  for (double v : values) total += v;
  r.mean = total / values.size();
  const Clusters g = Group(values, clusters);
  const int k = static_cast<int>(g.sum.size());
  Rng rng(seed);
  std::vector<double> means;
  means.reserve(resamples);
  for (int b = 0; b < resamples; ++b) {
    double s = 0.0;
    int count = 0;
    for (int i = 0; i < k; ++i) {
      const size_t c = static_cast<size_t>(rng.Int(0, k - 1));
      s += g.sum[c];
      count += g.count[c];
    }
    means.push_back(s / count);
  }
  std::sort(means.begin(), means.end());
  r.lo = means[static_cast<size_t>(0.025 * (resamples - 1))];
  r.hi = means[static_cast<size_t>(0.975 * (resamples - 1))];
  return r;
}

double NormalQuantile(double p) {
  ZSN_CHECK(p > 0.0 && p < 1.0);
  // Bisection on the CDF 0.5 erfc(-z / sqrt 2): monotone, to well below 1e-12.
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Power ClusteredPower(const std::vector<double>& values, const std::vector<std::string>& clusters, double alpha,
                     double power) {
  ZSN_CHECK(alpha > 0.0 && alpha < 1.0 && power > 0.0 && power < 1.0);
  Power p;
  p.n = static_cast<int>(values.size());
  const Clusters g = Group(values, clusters);
  p.clusters = static_cast<int>(g.sum.size());
  if (p.n == 0) {
    p.se = p.se_independent = p.mdd = kInf;
    return p;
  }
  double total = 0.0;
  for (double v : values) total += v;
  p.mean = total / p.n;
  double ss = 0.0;
  for (double v : values) ss += (v - p.mean) * (v - p.mean);
  p.variance = p.n > 1 ? ss / (p.n - 1) : 0.0;
  p.se_independent = p.n > 1 ? std::sqrt(p.variance / p.n) : kInf;
  if (p.clusters < 2) {
    p.se = p.mdd = kInf;
    return p;
  }
  double between = 0.0;
  for (size_t c = 0; c < g.sum.size(); ++c) {
    const double r = g.sum[c] - g.count[c] * p.mean;
    between += r * r;
  }
  const double k = p.clusters, n = p.n;
  p.se = std::sqrt(k / (k - 1.0) * between / (n * n));
  if (p.se > 0.0 && p.se_independent > 0.0) p.design_effect = (p.se * p.se) / (p.se_independent * p.se_independent);
  const double m = n / k;
  p.icc = m > 1.0 ? (p.design_effect - 1.0) / (m - 1.0) : 0.0;
  p.mdd = (NormalQuantile(1.0 - alpha / 2.0) + NormalQuantile(power)) * p.se;
  return p;
}

double HousesNeeded(const Power& measured, double mdd, int per_house, double alpha, double power) {
  if (!(mdd > 0.0) || per_house < 1) return kInf;
  const double z = NormalQuantile(1.0 - alpha / 2.0) + NormalQuantile(power);
  const double rho = std::max(0.0, measured.icc);
  const double var_mean_one_house = measured.variance * (1.0 + (per_house - 1) * rho) / per_house;
  return std::ceil(z * z * var_mean_one_house / (mdd * mdd));
}

}  // namespace zsn::bench
