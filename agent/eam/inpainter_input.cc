#include "agent/eam/inpainter_input.h"

#include <algorithm>
#include <array>

#include "core/error.h"

namespace zsn::agent::eam {

PlanWindow InpainterWindow(const RoomTypeMap& map, const Eigen::Vector2d& robot, int size, double cell,
                           bool on_robot) {
  PlanWindow w;
  w.size = size;
  w.cell = cell;
  if (on_robot) {
    w.center = robot;
    return w;
  }
  int r0 = map.rows, r1 = -1, c0 = map.cols, c1 = -1;
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      if (!map.observed[static_cast<size_t>(r) * map.cols + c]) continue;
      r0 = std::min(r0, r), r1 = std::max(r1, r), c0 = std::min(c0, c), c1 = std::max(c1, c);
    }
  }
  if (r1 < 0) {
    w.center = robot;
    return w;
  }
  const Eigen::Vector2d lo = map.origin + Eigen::Vector2d(c0, r0) * map.cell;
  const Eigen::Vector2d hi = map.origin + Eigen::Vector2d(c1 + 1, r1 + 1) * map.cell;
  w.center = (hi - lo).maxCoeff() <= size * cell ? Eigen::Vector2d(0.5 * (lo + hi)) : robot;
  return w;
}

std::vector<uint8_t> WallCells(const RoomTypeMap& m, const WallRule& rule) {
  if (m.obstacle.size() != m.size()) throw Error("WallCells: the map has no obstacle layer");
  const bool tall = rule.tall && m.tall.size() == m.size();
  auto obstacle = [&](int r, int c) {
    return r >= 0 && c >= 0 && r < m.rows && c < m.cols && m.obstacle[static_cast<size_t>(r) * m.cols + c] != 0;
  };
  // The run of obstacle cells through (r, c) along (dr, dc), counted up to `cap`.
  auto run = [&](int r, int c, int dr, int dc, int cap) {
    int n = 1;
    for (int s = 1; n < cap && obstacle(r + s * dr, c + s * dc); ++s) ++n;
    for (int s = 1; n < cap && obstacle(r - s * dr, c - s * dc); ++s) ++n;
    return n;
  };
  // Pairs of perpendicular directions: across, along.
  static const int dirs[4][4] = {{0, 1, 1, 0}, {1, 0, 0, 1}, {1, 1, 1, -1}, {1, -1, 1, 1}};
  std::vector<uint8_t> out(m.size(), 0);
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const size_t i = static_cast<size_t>(r) * m.cols + c;
      if (!m.obstacle[i]) continue;
      if (tall && m.tall[i]) {
        out[i] = 1;
        continue;
      }
      // A diagonal wall (an 8-connected line) is also thin along both axes;
      // a block's corner and faces are not.
      const bool axis_thin = run(r, c, 0, 1, rule.thin + 1) <= rule.thin && run(r, c, 1, 0, rule.thin + 1) <= rule.thin;
      for (int k = 0; k < 4 && !out[i]; ++k) {
        const int* d = dirs[k];
        if (k >= 2 && !axis_thin) continue;
        out[i] = run(r, c, d[0], d[1], rule.thin + 1) <= rule.thin && run(r, c, d[2], d[3], rule.long_run) >= rule.long_run;
      }
    }
  }
  // The corners where two walls meet (thick along both axes): an obstacle with
  // a wall beside it along x and another along y.
  std::vector<uint8_t> corners = out;
  auto wall = [&](int r, int c) { return r >= 0 && c >= 0 && r < m.rows && c < m.cols && out[static_cast<size_t>(r) * m.cols + c]; };
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const size_t i = static_cast<size_t>(r) * m.cols + c;
      if (m.obstacle[i] && !out[i] && (wall(r, c - 1) || wall(r, c + 1)) && (wall(r - 1, c) || wall(r + 1, c))) corners[i] = 1;
    }
  }
  return corners;
}

diffusion::PlanGrid InpainterInput(const RoomTypeMap& m, const PlanWindow& window, const WallRule& rule) {
  if (m.type.size() != m.size() || m.observed.size() != m.size() ||
      (!m.observed_type.empty() && m.observed_type.size() != m.size())) {
    throw Error("InpainterInput: the map's layers do not match its size");
  }
  const std::vector<int8_t>& types = m.observed_type.empty() ? m.type : m.observed_type;
  const GridGeometry geometry{m.origin, m.cell, m.rows, m.cols};
  const std::vector<uint8_t> walls = WallCells(m, rule);
  diffusion::PlanGrid g(window.size, diffusion::kUnknown, window.cell);
  g.name = "eam";
  const std::vector<std::vector<int>> cover = WindowCover(window, geometry);
  for (size_t j = 0; j < cover.size(); ++j) {
    std::array<int, diffusion::kNumRooms> votes{};
    int wall = 0, typed = 0;
    for (int i : cover[j]) {
      if (m.obstacle[i]) {
        wall += walls[i];
        continue;
      }
      const int t = types[i];
      if (m.observed[i] && t >= 0 && t < diffusion::kNumRooms) ++votes[t], ++typed;
    }
    if (wall > 0) {
      g.cells[j] = diffusion::kWall;
    } else if (typed > 0 && typed * 2 >= static_cast<int>(cover[j].size())) {
      g.cells[j] = static_cast<uint8_t>(std::max_element(votes.begin(), votes.end()) - votes.begin());
    }
  }
  return g;
}

}  // namespace zsn::agent::eam
