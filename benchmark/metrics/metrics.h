// ObjectNav metrics as DESIGN.md and Habitat define them, computed from ground
// truth after an episode:
//   success  S = called stop and the geodesic distance to the nearest goal view
//            point is below success_distance (default 0.1 m);
//   SPL      S * d0 / max(d0, L), d0 the start geodesic, L the path length (sum of
//            per-step Euclidean displacements);
//   SoftSPL  max(0, 1 - dT / d0) * d0 / max(d0, L), dT the final geodesic;
//   DTG      dT, the final geodesic distance to the nearest view point.
// Summaries are plain means over episodes with 95% bootstrap intervals (seeded).
#pragma once

#include <cstdint>
#include <vector>

namespace zsn::bench {

inline constexpr double kDefaultSuccessDistance = 0.1;

struct EpisodeOutcome {
  bool called_stop = false;
  double d0 = 0.0;              // start geodesic to the nearest view point, m
  double final_distance = 0.0;  // dT, m (may be +inf if unreachable)
  double path_length = 0.0;     // L, m
  int steps = 0;
  int collisions = 0;
};

struct EpisodeMetrics {
  bool success = false;
  double spl = 0.0;
  double soft_spl = 0.0;
  double dtg = 0.0;
};

EpisodeMetrics ComputeMetrics(const EpisodeOutcome& outcome, double success_distance = kDefaultSuccessDistance);

struct MeanInterval {
  double mean = 0.0;
  double lo = 0.0;  // 95% bootstrap interval
  double hi = 0.0;
  int n = 0;
};

// Percentile bootstrap of the mean (resamples with replacement; seeded). Over
// per-episode differences of two configurations on the same episodes it is
// the paired bootstrap of the difference of their means.
MeanInterval BootstrapMean(const std::vector<double>& values, uint64_t seed, int resamples = 2000);

// McNemar's exact test on paired successes: of the episodes where exactly one
// of A and B succeeded, `a_only` were A's and `b_only` B's; under the null
// each is A's with probability 1/2, and p is the two-sided binomial tail,
// min(1, 2 * P[X <= min(a_only, b_only)]) for X ~ Bin(a_only + b_only, 1/2)
// (1 when there are no such episodes).
struct McNemar {
  int a_only = 0;
  int b_only = 0;
  double p = 1.0;
};
McNemar ExactMcNemar(int a_only, int b_only);

}  // namespace zsn::bench
