// Statistics for episodes that cluster by house. Episodes of one house share its
// layout, its furniture and often its target, so they are not independent: an
// interval that resamples episodes as if they were is too narrow, the more so
// the more episodes a house has. Here the house is the unit:
//   - ClusterBootstrapMean: the percentile bootstrap that resamples whole
//     clusters with replacement (the mean of a resample: its values' sum over
//     its count). With one value per cluster it is BootstrapMean, draw for draw.
//   - Power: the cluster-robust standard error of a mean (CR1: k / (k - 1) of
//     the sum over clusters of (S_c - n_c * mean)^2, over N^2), the design effect
//     (that variance over the independent-episode one), the intra-class
//     correlation it implies ((design effect - 1) / (mean cluster size - 1),
//     which takes the clusters as of equal size), and the minimum detectable
//     difference: the smallest true mean a two-sided test at level alpha finds
//     with the given power, (t(1 - alpha / 2) + t(power)) * SE with k - 1
//     degrees of freedom (2.80 * SE for many clusters; 4.16 with 4). Over
//     paired per-episode differences (A - B) the SE holds the observed
//     discordance (for success) and the clustering.
//   - HousesNeeded: from a Power measured on one set, the houses a set of m
//     episodes per house needs for a wanted minimum detectable difference
//     (variance sigma^2 (1 + (m - 1) rho) / (k m), rho clamped at 0; the ICC
//     carried over to another cluster size is an approximation).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "benchmark/metrics/metrics.h"

namespace zsn::bench {

// `clusters[i]` names the cluster of `values[i]` (sizes must match: a bug
// otherwise). Clusters are drawn in the order they first appear.
MeanInterval ClusterBootstrapMean(const std::vector<double>& values, const std::vector<std::string>& clusters,
                                  uint64_t seed, int resamples = 2000);

struct Power {
  int n = 0;                   // values
  int clusters = 0;            // k
  double mean = 0.0;
  double variance = 0.0;       // of one value (sample variance, N - 1)
  double se = 0.0;             // cluster-robust standard error of the mean; +inf with fewer than 2 clusters
  double se_independent = 0.0; // the same as if every value were its own cluster
  double design_effect = 1.0;  // (se / se_independent)^2; 1 where either is 0
  double icc = 0.0;            // (design_effect - 1) / (mean cluster size - 1); 0 with one value a cluster
  double mdd = 0.0;            // minimum detectable difference (same units as the values); +inf as se, 0 when se is
};

inline constexpr double kPowerAlpha = 0.05;
inline constexpr double kPowerLevel = 0.8;

Power ClusteredPower(const std::vector<double>& values, const std::vector<std::string>& clusters,
                     double alpha = kPowerAlpha, double power = kPowerLevel);

// z with P[Z <= z] = p for a standard normal Z, 0 < p < 1.
double NormalQuantile(double p);
// t with P[T <= t] = p for Student's T with `dof` degrees of freedom.
double StudentQuantile(double p, double dof);

// Houses (whole, rounded up) for a minimum detectable difference `mdd` with
// `per_house` episodes in each, from the variance and intra-class correlation
// of `measured`; +inf when `mdd` is not positive.
double HousesNeeded(const Power& measured, double mdd, int per_house, double alpha = kPowerAlpha,
                    double power = kPowerLevel);

}  // namespace zsn::bench
