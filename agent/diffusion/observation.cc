#include "agent/diffusion/observation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <queue>

#include "core/error.h"
#include "core/rng.h"

namespace zsn::agent::diffusion {
namespace {

bool Walkable(uint8_t c) { return IsRoom(c) || c == kDoor; }

// Shortest 4-connected path over walkable cells from `from` to `to`, as cell
// indices after `from`; empty when unreachable.
std::vector<int> Path(const PlanGrid& g, int from, int to) {
  const int n = g.size;
  std::vector<int> parent(g.cells.size(), -1);
  std::queue<int> q;
  parent[from] = from;
  q.push(from);
  static constexpr int kDr[4] = {-1, 1, 0, 0}, kDc[4] = {0, 0, -1, 1};
  while (!q.empty()) {
    const int i = q.front();
    q.pop();
    if (i == to) break;
    const int r = i / n, c = i % n;
    for (int d = 0; d < 4; ++d) {
      const int rr = r + kDr[d], cc = c + kDc[d];
      if (!g.InBounds(rr, cc)) continue;
      const int j = rr * n + cc;
      if (parent[j] >= 0 || !Walkable(g.cells[j])) continue;
      parent[j] = i;
      q.push(j);
    }
  }
  if (parent[to] < 0) return {};
  std::vector<int> path;
  for (int i = to; i != from; i = parent[i]) path.push_back(i);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

void Look(const PlanGrid& g, int row, int col, double radius_cells, std::vector<uint8_t>& mask) {
  const int reach = static_cast<int>(std::floor(radius_cells));
  const double r2 = radius_cells * radius_cells;
  mask[static_cast<size_t>(row) * g.size + col] = 1;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (dr * dr + dc * dc > r2) continue;
      const int tr = row + dr, tc = col + dc;
      if (!g.InBounds(tr, tc)) continue;
      // Walk the line (Bresenham) from the robot to the target; any wall before it blocks.
      int r = row, c = col;
      const int sr = dr > 0 ? 1 : -1, sc = dc > 0 ? 1 : -1;
      const int ar = std::abs(dr), ac = std::abs(dc);
      int err = ac - ar;
      bool blocked = false;
      while (r != tr || c != tc) {
        if ((r != row || c != col) && g.at(r, c) == kWall) {
          blocked = true;
          break;
        }
        const int e2 = 2 * err;
        if (e2 > -ar) {
          err -= ar;
          c += sc;
        }
        if (e2 < ac) {
          err += ac;
          r += sr;
        }
      }
      if (!blocked) mask[static_cast<size_t>(tr) * g.size + tc] = 1;
    }
  }
}

PlanGrid Hide(const PlanGrid& truth, const std::vector<uint8_t>& mask) {
  if (mask.size() != truth.cells.size()) throw Error("Hide: mask size does not match the grid");
  PlanGrid out = truth;
  for (size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) out.cells[i] = kUnknown;
  }
  return out;
}

Observation Explore(const PlanGrid& truth, double fraction, uint64_t seed, const ExploreOptions& o) {
  std::vector<int> floor;
  for (size_t i = 0; i < truth.cells.size(); ++i) {
    if (IsRoom(truth.cells[i])) floor.push_back(static_cast<int>(i));
  }
  if (floor.empty()) throw Error("Explore: plan " + truth.name + " has no floor cells");
  const int house = truth.HouseCells();
  const int n = truth.size;
  Rng rng(seed);
  std::vector<uint8_t> mask(truth.cells.size(), 0);
  int here = floor[static_cast<size_t>(rng.Int(0, static_cast<int>(floor.size()) - 1))];
  const double radius = o.view_radius / truth.cell;
  auto observed = [&] {
    int seen = 0;
    for (size_t i = 0; i < mask.size(); ++i) seen += mask[i] && truth.cells[i] != kOutside;
    return seen;
  };
  Look(truth, here / n, here % n, radius, mask);
  int seen = observed();
  // Goals are drawn among floor cells, unseen ones first; a walk stops early
  // once enough is seen; 50 walks in a row that show nothing new end it.
  int stale = 0;
  while (seen < fraction * house && stale < 50) {
    const int goal = floor[static_cast<size_t>(rng.Int(0, static_cast<int>(floor.size()) - 1))];
    if (mask[goal] && stale < 20) {
      ++stale;
      continue;
    }
    const std::vector<int> path = Path(truth, here, goal);
    const int before = seen;
    for (size_t s = 0; s < path.size(); ++s) {
      here = path[s];
      if ((s + 1) % static_cast<size_t>(std::max(1, o.look_every)) == 0 || s + 1 == path.size()) {
        Look(truth, here / n, here % n, radius, mask);
        seen = observed();
        if (seen >= fraction * house) break;
      }
    }
    stale = seen > before ? 0 : stale + 1;
  }
  Observation out;
  out.mask = std::move(mask);
  out.known = Hide(truth, out.mask);
  out.fraction = house > 0 ? static_cast<double>(seen) / house : 0.0;
  return out;
}

}  // namespace zsn::agent::diffusion
