#include "agent/planning/tsp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace zsn::agent {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A stop's chance is capped below 1, so that a leg after it keeps a weight
// (0 x an unreachable leg would be no cost).
constexpr double kMaxFound = 1.0 - 1e-6;
// The most points solved exactly (2^20 visited sets of 20 ends: 160 MiB).
constexpr int kMaxExact = 20;

void CheckMatrix(const std::vector<std::vector<double>>& cost) {
  if (cost.empty()) throw Error("TSP: the cost matrix has no rows (point 0 is the start)");
  for (size_t i = 0; i < cost.size(); ++i) {
    if (cost[i].size() != cost.size()) {
      throw Error("TSP: row " + std::to_string(i) + " has " + std::to_string(cost[i].size()) + " entries, wanted " +
                  std::to_string(cost.size()));
    }
    for (size_t j = 0; j < cost.size(); ++j) {
      if (i != j && (std::isnan(cost[i][j]) || cost[i][j] < 0.0)) {
        throw Error("TSP: cost[" + std::to_string(i) + "][" + std::to_string(j) + "] is negative or NaN");
      }
    }
  }
}

void CheckConfig(const TspConfig& config) {
  if (config.max_exact < 0 || config.max_exact > kMaxExact) {
    throw Error("TSP: max_exact " + std::to_string(config.max_exact) + " is outside [0, " + std::to_string(kMaxExact) + "]");
  }
}

// `left[mask]`: the weight of a leg leaving the points of `mask` visited (1
// for the plain tour; the chance nothing was found there for the search tour).
Tour HeldKarp(const std::vector<std::vector<double>>& cost, const std::vector<double>& left) {
  const int n = static_cast<int>(cost.size()) - 1;  // points besides the start, numbered 1..n
  const size_t full = (size_t{1} << n) - 1;
  // best[mask][j]: cheapest path from 0 through the points of `mask`, ending at point j+1 (in mask).
  std::vector<double> best((full + 1) * n, kInf);
  std::vector<int> parent((full + 1) * n, -1);
  for (int j = 0; j < n; ++j) best[(size_t{1} << j) * n + j] = cost[0][j + 1];
  for (size_t mask = 1; mask <= full; ++mask) {
    for (int j = 0; j < n; ++j) {
      if (!(mask & (size_t{1} << j))) continue;
      const double here = best[mask * n + j];
      if (here == kInf) continue;
      for (int k = 0; k < n; ++k) {
        if (mask & (size_t{1} << k)) continue;
        const size_t next = mask | (size_t{1} << k);
        const double c = here + (left.empty() ? 1.0 : left[mask]) * cost[j + 1][k + 1];
        if (c < best[next * n + k]) {
          best[next * n + k] = c;
          parent[next * n + k] = j;
        }
      }
    }
  }
  int end = 0;
  for (int j = 1; j < n; ++j) {
    if (best[full * n + j] < best[full * n + end]) end = j;
  }
  Tour t;
  t.exact = true;
  t.cost = best[full * n + end];
  std::vector<int> reversed;
  size_t mask = full;
  int j = end;
  if (t.cost == kInf) {
    // Some point cannot be reached at all: the heuristic orders what it can.
    return {};
  }
  while (j >= 0) {
    reversed.push_back(j + 1);
    const int p = parent[mask * n + j];
    mask &= ~(size_t{1} << j);
    j = p;
  }
  t.order.push_back(0);
  t.order.insert(t.order.end(), reversed.rbegin(), reversed.rend());
  return t;
}

Tour Heuristic(const std::vector<std::vector<double>>& cost, int max_sweeps) {
  const int n = static_cast<int>(cost.size());
  std::vector<int> order{0};
  std::vector<char> used(n, 0);
  used[0] = 1;
  for (int step = 1; step < n; ++step) {
    const int last = order.back();
    int pick = -1;
    for (int k = 0; k < n; ++k) {
      if (!used[k] && (pick < 0 || cost[last][k] < cost[last][pick])) pick = k;
    }
    used[pick] = 1;
    order.push_back(pick);
  }
  double best = TourCost(cost, order);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    bool improved = false;
    // 2-opt: reverse order[i..j] (the start stays first).
    for (int i = 1; i + 1 < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        std::vector<int> cand = order;
        std::reverse(cand.begin() + i, cand.begin() + j + 1);
        const double c = TourCost(cost, cand);
        if (c < best - 1e-12) {
          best = c;
          order = std::move(cand);
          improved = true;
        }
      }
    }
    // or-opt: move a run of 1..3 points elsewhere.
    for (int len = 1; len <= 3; ++len) {
      for (int i = 1; i + len <= n; ++i) {
        for (int at = 1; at + len <= n; ++at) {
          if (at == i) continue;
          std::vector<int> rest(order.begin(), order.begin() + i);
          rest.insert(rest.end(), order.begin() + i + len, order.end());
          std::vector<int> cand(rest.begin(), rest.begin() + at);
          cand.insert(cand.end(), order.begin() + i, order.begin() + i + len);
          cand.insert(cand.end(), rest.begin() + at, rest.end());
          const double c = TourCost(cost, cand);
          if (c < best - 1e-12) {
            best = c;
            order = std::move(cand);
            improved = true;
          }
        }
      }
    }
    if (!improved) break;
  }
  Tour t;
  t.order = std::move(order);
  t.cost = best;
  return t;
}

}  // namespace

double TourCost(const std::vector<std::vector<double>>& cost, const std::vector<int>& order) {
  double c = 0.0;
  for (size_t i = 1; i < order.size(); ++i) c += cost[order[i - 1]][order[i]];
  return c;
}

Tour SolveOpenTour(const std::vector<std::vector<double>>& cost, const TspConfig& config) {
  CheckMatrix(cost);
  CheckConfig(config);
  const int n = static_cast<int>(cost.size()) - 1;
  if (n == 0) return Tour{{0}, 0.0, true};
  if (n <= config.max_exact) {
    Tour t = HeldKarp(cost, {});
    if (!t.order.empty()) return t;
  }
  return Heuristic(cost, config.max_sweeps);
}

double SearchTourCost(const std::vector<std::vector<double>>& cost, const std::vector<double>& found,
                      const std::vector<int>& order) {
  double c = 0.0, left = 1.0;
  for (size_t i = 1; i < order.size(); ++i) {
    c += left * cost[order[i - 1]][order[i]];
    left *= 1.0 - std::min(found[order[i]], kMaxFound);
  }
  return c;
}

Tour SolveSearchTour(const std::vector<std::vector<double>>& cost, const std::vector<double>& found,
                     const TspConfig& config) {
  CheckMatrix(cost);
  CheckConfig(config);
  if (found.size() != cost.size()) {
    throw Error("search tour: " + std::to_string(found.size()) + " chances for " + std::to_string(cost.size()) + " points");
  }
  for (size_t i = 1; i < found.size(); ++i) {
    if (!(found[i] >= 0.0 && found[i] <= 1.0)) {
      throw Error("search tour: the chance at point " + std::to_string(i) + " is not in [0, 1]");
    }
  }
  const int n = static_cast<int>(cost.size()) - 1;
  if (n == 0) return Tour{{0}, 0.0, true};
  if (n <= config.max_exact) {
    std::vector<double> left(size_t{1} << n, 1.0);
    for (size_t mask = 1; mask < left.size(); ++mask) {
      for (int j = 0; j < n; ++j) {
        if (mask & (size_t{1} << j)) left[mask] *= 1.0 - std::min(found[j + 1], kMaxFound);
      }
    }
    Tour t = HeldKarp(cost, left);
    if (!t.order.empty()) return t;
  }
  // Beyond the exact size: the plain tour's order, costed as a search.
  Tour t = Heuristic(cost, config.max_sweeps);
  t.cost = SearchTourCost(cost, found, t.order);
  return t;
}

}  // namespace zsn::agent
