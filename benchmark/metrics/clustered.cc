#include "benchmark/metrics/clustered.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.h"
#include "core/rng.h"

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

namespace {

// The regularized incomplete beta I_x(a, b) by its continued fraction (modified Lentz), x in [0, 1].
double IncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - IncompleteBeta(b, a, 1.0 - x);
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x)) / a;
  constexpr double kTiny = 1e-300;
  double f = 1.0, c = 1.0, d = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const int m = i / 2;
    double num;
    if (i == 0) {
      num = 1.0;
    } else if (i % 2 == 0) {
      num = (m * (b - m) * x) / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    } else {
      num = -((a + m) * (a + b + m) * x) / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
    }
    d = 1.0 + num * d;
    if (std::abs(d) < kTiny) d = kTiny;
    d = 1.0 / d;
    c = 1.0 + num / c;
    if (std::abs(c) < kTiny) c = kTiny;
    const double cd = c * d;
    f *= cd;
    if (std::abs(1.0 - cd) < 1e-15) break;
  }
  return front * (f - 1.0);
}

double StudentCdf(double t, double dof) {
  const double tail = 0.5 * IncompleteBeta(dof / 2.0, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

// (t(1 - alpha / 2) + t(power)) with k - 1 degrees of freedom.
double PowerFactor(int clusters, double alpha, double power) {
  const double dof = std::max(1, clusters - 1);
  return StudentQuantile(1.0 - alpha / 2.0, dof) + StudentQuantile(power, dof);
}

}  // namespace

double StudentQuantile(double p, double dof) {
  ZSN_CHECK(p > 0.0 && p < 1.0 && dof > 0.0);
  double lo = -1e3, hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (StudentCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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
  p.mdd = PowerFactor(p.clusters, alpha, power) * p.se;
  return p;
}

double HousesNeeded(const Power& measured, double mdd, int per_house, double alpha, double power) {
  if (!(mdd > 0.0) || per_house < 1) return kInf;
  const double rho = std::max(0.0, measured.icc);
  const double var_mean_one_house = measured.variance * (1.0 + (per_house - 1) * rho) / per_house;
  // k = ceil(q(k)^2 v / mdd^2), q with k - 1 degrees of freedom: from the normal's q up to the fixed point.
  const double z = NormalQuantile(1.0 - alpha / 2.0) + NormalQuantile(power);
  double k = std::max(2.0, std::ceil(z * z * var_mean_one_house / (mdd * mdd)));
  for (int i = 0; i < 50; ++i) {
    if (k > 1e7) return k;  // the t factor is the normal's there
    const double q = PowerFactor(static_cast<int>(k), alpha, power);
    const double next = std::max(2.0, std::ceil(q * q * var_mean_one_house / (mdd * mdd)));
    if (next == k) break;
    k = next;
  }
  return k;
}

}  // namespace zsn::bench
