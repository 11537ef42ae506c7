// Resampling between the agent's map grid (row = y northwards, cells of the
// map's size) and a floor-plan model's grid (a square window, row 0 = north,
// cells of the model's size), by nearest cell: each target cell takes the
// source cell that contains its centre. Given as index maps so any layer can
// be carried across.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace zsn::agent::eam {

struct GridGeometry {  // the agent's map: cell (0, 0)'s corner at origin, row = y
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double cell = 0.2;
  int rows = 0, cols = 0;
};

struct PlanWindow {  // the model's grid: `size` x `size` cells, row 0 at the north edge
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // plan point at the window's centre
  int size = 64;
  double cell = 0.25;
  // The plan point at the centre of window cell (row, col).
  Eigen::Vector2d Center(int row, int col) const {
    const double half = 0.5 * size * cell;
    return {center.x() - half + (col + 0.5) * cell, center.y() + half - (row + 0.5) * cell};
  }
  // The window cell (row * size + col) holding plan point p, -1 outside.
  int IndexOf(const Eigen::Vector2d& p) const;
};

// For each window cell (row-major), the map cell index (row * cols + col)
// holding its centre, or -1 outside the map.
std::vector<int> WindowToMap(const PlanWindow& window, const GridGeometry& map);
// For each window cell, every map cell its square overlaps (none outside the map).
std::vector<std::vector<int>> WindowCover(const PlanWindow& window, const GridGeometry& map);
// For each map cell, the window cell holding its centre, or -1 outside the window.
std::vector<int> MapToWindow(const GridGeometry& map, const PlanWindow& window);

}  // namespace zsn::agent::eam
