#include "agent/planning/tsp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rng.h"

namespace zsn::agent {
namespace {

using Matrix = std::vector<std::vector<double>>;

Matrix Euclidean(const std::vector<std::pair<double, double>>& p) {
  Matrix m(p.size(), std::vector<double>(p.size(), 0.0));
  for (size_t i = 0; i < p.size(); ++i) {
    for (size_t j = 0; j < p.size(); ++j) m[i][j] = std::hypot(p[i].first - p[j].first, p[i].second - p[j].second);
  }
  return m;
}

double BruteForce(const Matrix& m) {
  std::vector<int> rest;
  for (int i = 1; i < static_cast<int>(m.size()); ++i) rest.push_back(i);
  double best = std::numeric_limits<double>::infinity();
  do {
    std::vector<int> order{0};
    order.insert(order.end(), rest.begin(), rest.end());
    best = std::min(best, TourCost(m, order));
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}

bool IsPermutationFromZero(const std::vector<int>& order, size_t n) {
  if (order.size() != n || order[0] != 0) return false;
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < n; ++i) {
    if (sorted[i] != static_cast<int>(i)) return false;
  }
  return true;
}

TEST(Tsp, PointsOnALineGoToTheNearEndFirst) {
  // Robot at 0; goals at -1, 1, 2, 3 m: the short way is -1 first (1 + 2 + 1 + 1 = 5 m),
  // not 1, 2, 3 and back to -1 (1 + 1 + 1 + 4 = 7 m).
  const Matrix m = Euclidean({{0, 0}, {3, 0}, {-1, 0}, {1, 0}, {2, 0}});
  const Tour t = SolveOpenTour(m);
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.order, (std::vector<int>{0, 2, 3, 4, 1}));
  EXPECT_DOUBLE_EQ(t.cost, 5.0);
}

TEST(Tsp, HeldKarpMatchesBruteForceOnRandomAsymmetricInstances) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < 5; ++trial) {
      Matrix m(n, std::vector<double>(n, 0.0));
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) m[i][j] = i == j ? 0.0 : u(rng);
      }
      const Tour t = SolveOpenTour(m);
      ASSERT_TRUE(IsPermutationFromZero(t.order, n));
      EXPECT_TRUE(t.exact);
      EXPECT_NEAR(t.cost, BruteForce(m), 1e-9) << "n=" << n << " trial " << trial;
      EXPECT_NEAR(t.cost, TourCost(m, t.order), 1e-9);
    }
  }
}

TEST(Tsp, HeuristicIsValidAndNearTheOptimumOnEuclideanInstances) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  TspConfig heuristic;
  heuristic.max_exact = 0;
  double ratio_sum = 0.0;
  int trials = 0;
  for (int n = 3; n <= 9; ++n) {
    for (int trial = 0; trial < 6; ++trial) {
      std::vector<std::pair<double, double>> p;
      for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng));
      const Matrix m = Euclidean(p);
      const Tour h = SolveOpenTour(m, heuristic);
      ASSERT_TRUE(IsPermutationFromZero(h.order, n));
      EXPECT_FALSE(h.exact);
      const double opt = BruteForce(m);
      EXPECT_GE(h.cost, opt - 1e-9);
      // 2-opt + or-opt local optima on small planar instances stay within 20% here.
      EXPECT_LE(h.cost, 1.2 * opt) << "n=" << n << " trial " << trial;
      ratio_sum += h.cost / opt;
      ++trials;
    }
  }
  EXPECT_LT(ratio_sum / trials, 1.03);
}

TEST(Tsp, BeyondTheExactLimitAConvexRingIsVisitedInRingOrder) {
  // 20 points on a circle, the robot on it too: the optimum walks round the ring
  // one way (19 chords); any crossing is undone by 2-opt.
  std::vector<std::pair<double, double>> p;
  for (int i = 0; i < 20; ++i) p.emplace_back(std::cos(2 * M_PI * i / 20), std::sin(2 * M_PI * i / 20));
  const Matrix m = Euclidean(p);
  const Tour t = SolveOpenTour(m);
  EXPECT_FALSE(t.exact);
  ASSERT_TRUE(IsPermutationFromZero(t.order, 20));
  EXPECT_NEAR(t.cost, 19 * m[0][1], 1e-9);
}

TEST(Tsp, UnreachablePointsGoLast) {
  const double inf = std::numeric_limits<double>::infinity();
  // Point 1 cannot be reached from anywhere: the reachable 2, 3 come first.
  const Matrix m = {{0, inf, 1, 2}, {inf, 0, inf, inf}, {1, inf, 0, 1}, {2, inf, 1, 0}};
  const Tour t = SolveOpenTour(m);
  ASSERT_TRUE(IsPermutationFromZero(t.order, 4));
  EXPECT_EQ(t.order, (std::vector<int>{0, 2, 3, 1}));
  EXPECT_TRUE(std::isinf(t.cost));
}

TEST(Tsp, OnlyTheStart) {
  const Tour t = SolveOpenTour({{0.0}});
  EXPECT_EQ(t.order, (std::vector<int>{0}));
  EXPECT_EQ(t.cost, 0.0);
}

TEST(Tsp, BadMatricesAreErrors) {
  EXPECT_THROW(SolveOpenTour({}), Error);
  EXPECT_THROW(SolveOpenTour({{0, 1}, {1}}), Error);
  EXPECT_THROW(SolveOpenTour({{0, -1}, {1, 0}}), Error);
  EXPECT_THROW(SolveOpenTour({{0, std::nan("")}, {1, 0}}), Error);
}

// A likely stop a little farther comes before an unlikely near one: the
// plain tour goes to A (2 m, chance 0.05) then B (A to B 5 m): 7 m against
// 8 m; the search tour expects 2 + 0.95 x 5 = 6.75 m that way, and
// 3 + 0.1 x 5 = 3.5 m going to B (3 m, chance 0.9) first.
TEST(SearchTour, ALikelyStopComesBeforeANearerUnlikelyOne) {
  const Matrix m = {{0, 2, 3}, {2, 0, 5}, {3, 5, 0}};
  EXPECT_EQ(SolveOpenTour(m).order, (std::vector<int>{0, 1, 2}));
  const Tour t = SolveSearchTour(m, {0.0, 0.05, 0.9});
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.order, (std::vector<int>{0, 2, 1}));
  EXPECT_NEAR(t.cost, 3.5, 1e-9);
  EXPECT_NEAR(SearchTourCost(m, {0.0, 0.05, 0.9}, {0, 1, 2}), 6.75, 1e-9);
}

TEST(SearchTour, WithNoChanceItIsThePlainTour) {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 6;
    Matrix m(n, std::vector<double>(n, 0.0));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) m[i][j] = i == j ? 0.0 : rng.Uniform(0.5, 10.0);
    }
    const Tour plain = SolveOpenTour(m);
    const Tour search = SolveSearchTour(m, std::vector<double>(n, 0.0));
    EXPECT_EQ(search.order, plain.order) << "trial " << trial;
    EXPECT_NEAR(search.cost, plain.cost, 1e-9);
  }
}

// A certain stop first: the plain tour goes 0, B, A (2 + 1 m against 1 + 5),
// the search tour to A first (found there for sure: the leg after it weighs
// almost nothing), exactly. With an unreachable point (every tour infinite)
// it falls back to the plain tour's order: the point still last, the cost
// infinite, not NaN.
TEST(SearchTour, ACertainStopComesFirstAndLeavesLaterLegsWeighed) {
  const Matrix m = {{0, 1, 2}, {1, 0, 5}, {2, 1, 0}};
  EXPECT_EQ(SolveOpenTour(m).order, (std::vector<int>{0, 2, 1}));
  const Tour certain = SolveSearchTour(m, {0.0, 1.0, 0.0});
  EXPECT_TRUE(certain.exact);
  EXPECT_EQ(certain.order, (std::vector<int>{0, 1, 2}));
  EXPECT_NEAR(certain.cost, 1.0, 1e-4);
  EXPECT_GT(certain.cost, 1.0);  // the leg after a certain stop still weighs
  const double inf = std::numeric_limits<double>::infinity();
  const Matrix cut = {{0, 1, inf}, {1, 0, inf}, {inf, inf, 0}};
  const Tour t = SolveSearchTour(cut, {0.0, 1.0, 0.5});
  EXPECT_EQ(t.order, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(std::isinf(t.cost));
}

TEST(SearchTour, BadChancesAreErrors) {
  const Matrix m = {{0, 1}, {1, 0}};
  TspConfig huge;
  huge.max_exact = 64;  // 2^64 visited sets
  EXPECT_THROW(SolveSearchTour(m, {0.0, 0.5}, huge), Error);
  EXPECT_THROW(SolveOpenTour(m, huge), Error);
  EXPECT_THROW(SolveSearchTour(m, {0.0}), Error);
  EXPECT_THROW(SolveSearchTour(m, {0.0, 1.5}), Error);
  EXPECT_THROW(SolveSearchTour(m, {0.0, std::nan("")}), Error);
  EXPECT_THROW(SolveSearchTour({{0, -1}, {1, 0}}, {0.0, 0.5}), Error);
}

}  // namespace
}  // namespace zsn::agent
