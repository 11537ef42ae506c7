#include "agent/eam/plan_window.h"

#include <algorithm>
#include <cmath>

namespace zsn::agent::eam {

int PlanWindow::IndexOf(const Eigen::Vector2d& p) const {
  const double half = 0.5 * size * cell;
  const int col = static_cast<int>(std::floor((p.x() - (center.x() - half)) / cell));
  const int row = static_cast<int>(std::floor(((center.y() + half) - p.y()) / cell));
  if (row < 0 || col < 0 || row >= size || col >= size) return -1;
  return row * size + col;
}

std::vector<int> WindowToMap(const PlanWindow& w, const GridGeometry& m) {
  std::vector<int> out(static_cast<size_t>(w.size) * w.size, -1);
  for (int r = 0; r < w.size; ++r) {
    for (int c = 0; c < w.size; ++c) {
      const Eigen::Vector2d p = w.Center(r, c);
      const int mc = static_cast<int>(std::floor((p.x() - m.origin.x()) / m.cell));
      const int mr = static_cast<int>(std::floor((p.y() - m.origin.y()) / m.cell));
      if (mr >= 0 && mc >= 0 && mr < m.rows && mc < m.cols) out[static_cast<size_t>(r) * w.size + c] = mr * m.cols + mc;
    }
  }
  return out;
}

std::vector<std::vector<int>> WindowCover(const PlanWindow& w, const GridGeometry& m) {
  std::vector<std::vector<int>> out(static_cast<size_t>(w.size) * w.size);
  const double eps = 1e-9;
  for (int r = 0; r < w.size; ++r) {
    for (int c = 0; c < w.size; ++c) {
      const Eigen::Vector2d p = w.Center(r, c);
      const double h = 0.5 * w.cell;
      const int c0 = std::max(0, static_cast<int>(std::floor((p.x() - h - m.origin.x()) / m.cell + eps)));
      const int c1 = std::min(m.cols - 1, static_cast<int>(std::ceil((p.x() + h - m.origin.x()) / m.cell - eps)) - 1);
      const int r0 = std::max(0, static_cast<int>(std::floor((p.y() - h - m.origin.y()) / m.cell + eps)));
      const int r1 = std::min(m.rows - 1, static_cast<int>(std::ceil((p.y() + h - m.origin.y()) / m.cell - eps)) - 1);
      std::vector<int>& cells = out[static_cast<size_t>(r) * w.size + c];
      for (int mr = r0; mr <= r1; ++mr) {
        for (int mc = c0; mc <= c1; ++mc) cells.push_back(mr * m.cols + mc);
      }
    }
  }
  return out;
}

std::vector<int> MapToWindow(const GridGeometry& m, const PlanWindow& w) {
  std::vector<int> out(static_cast<size_t>(m.rows) * m.cols, -1);
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const Eigen::Vector2d p = m.origin + Eigen::Vector2d((c + 0.5) * m.cell, (r + 0.5) * m.cell);
      out[static_cast<size_t>(r) * m.cols + c] = w.IndexOf(p);
    }
  }
  return out;
}

}  // namespace zsn::agent::eam
