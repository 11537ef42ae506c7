// The order in which to visit a set of goal points (MHR's chosen frontiers and
// object points): an open tour that starts at point 0 (the robot), visits
// every other point once and ends anywhere, minimising the summed cost.
// Costs are path lengths on the agent's own map and may be asymmetric; an
// unreachable pair costs +infinity (such a leg is used only when nothing
// else is left, and then the tour's cost is infinite).
//
// Exact (Held-Karp dynamic programme) up to `max_exact` points besides the
// start; beyond, nearest neighbour improved by 2-opt and or-opt moves until
// no move helps (or `max_sweeps` sweeps). Deterministic: ties go to the
// lower index.
#pragma once

#include <vector>

namespace zsn::agent {

struct TspConfig {
  int max_exact = 12;    // points besides the start solved exactly (2^12 * 12^2 steps); at most 20 (else an error)
  int max_sweeps = 100;  // improvement sweeps of the heuristic beyond that
};

struct Tour {
  std::vector<int> order;  // point indices, starting with 0
  double cost = 0.0;
  bool exact = false;      // Held-Karp's optimum (else the heuristic's)
};

// `cost[i][j]`: from point i to point j; a square matrix with at least one
// row. Errors (zsn::Error) for a matrix that is not square or has a negative
// or NaN entry off the diagonal.
Tour SolveOpenTour(const std::vector<std::vector<double>>& cost, const TspConfig& config = {});

// The cost of visiting `order` in turn (no return leg).
double TourCost(const std::vector<std::vector<double>>& cost, const std::vector<int>& order);

// The search tour: the order that minimises the expected path until the
// target is found, each leg weighed by the chance it was not found at the
// stops before (`found[i]`: the chance at point i, in [0, 1], capped just
// below 1; found[0], the start, unused). With every chance 0 it is
// SolveOpenTour's tour. Exact (Held-Karp over visited sets) up to
// `max_exact` points; beyond, and when some point cannot be reached at all
// (every tour's cost is infinite), the heuristic's plain tour, costed as a
// search. Errors as SolveOpenTour's, and for chances of the wrong count or
// outside [0, 1].
Tour SolveSearchTour(const std::vector<std::vector<double>>& cost, const std::vector<double>& found,
                     const TspConfig& config = {});
// The expected cost of visiting `order` in turn as a search.
double SearchTourCost(const std::vector<std::vector<double>>& cost, const std::vector<double>& found,
                      const std::vector<int>& order);

}  // namespace zsn::agent
