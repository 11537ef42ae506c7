#include "agent/planning/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zsn::agent {

cv::Mat ClearanceWeight(const cv::Mat& obstacle_distance, const GridPlannerConfig& c) {
  cv::Mat w(obstacle_distance.size(), CV_32F);
  const float radius = static_cast<float>(c.robot_radius / c.resolution);
  const float range = static_cast<float>(std::max(c.clearance_range, 1e-6) / c.resolution);
  const float extra = static_cast<float>(c.clearance_cost);
  for (int y = 0; y < w.rows; ++y) {
    const float* d = obstacle_distance.ptr<float>(y);
    float* o = w.ptr<float>(y);
    for (int x = 0; x < w.cols; ++x) {
      const float beyond = std::max(0.0f, d[x] - radius);
      o[x] = 1.0f + extra * std::max(0.0f, 1.0f - beyond / range);
    }
  }
  return w;
}

GridPlanner::GridPlanner(const cv::Mat& traversable, const cv::Mat& weight, const Eigen::Vector2d& origin,
                         const Eigen::Vector2d& start, const GridPlannerConfig& config)
    : traversable_(traversable), origin_(origin), start_(start), config_(config) {
  const cv::Point s = ToCell(start);
  start_ok_ = s.x >= 0 && s.y >= 0 && s.x < traversable.cols && s.y < traversable.rows &&
              traversable.at<uint8_t>(s) != 0;
  std::vector<cv::Point> sources;
  if (start_ok_) sources.push_back(s);
  field_ = api::WeightedDistances(traversable, sources, config.resolution, weight, config.max_settled);
}

cv::Point GridPlanner::ToCell(const Eigen::Vector2d& p) const {
  return cv::Point(static_cast<int>(std::floor((p.x() - origin_.x()) / config_.resolution)),
                   static_cast<int>(std::floor((p.y() - origin_.y()) / config_.resolution)));
}

Eigen::Vector2d GridPlanner::Center(const cv::Point& c) const {
  return origin_ + Eigen::Vector2d((c.x + 0.5) * config_.resolution, (c.y + 0.5) * config_.resolution);
}

double GridPlanner::Cost(const cv::Point& cell) const {
  return field_.Reached(cell) ? field_.cost.at<float>(cell) : std::numeric_limits<double>::infinity();
}

PlanResult GridPlanner::PathTo(const Eigen::Vector2d& goal) const { return PathToCell(ToCell(goal)); }

PlanResult GridPlanner::PathToCell(const cv::Point& goal) const {
  PlanResult r;
  if (!start_ok_) {
    r.reason = "the start is not traversable on the map";
    return r;
  }
  const std::vector<cv::Point> cells = field_.PathTo(goal);
  if (cells.empty()) {
    r.reason = field_.capped ? "no path found within the work cap" : "the goal is not reachable on the map";
    return r;
  }
  // Line-of-sight pulling: from each kept cell, jump to the furthest later
  // cell seen straight from it (and within max_segment).
  const double max_cells = config_.max_segment / config_.resolution;
  std::vector<cv::Point> kept{cells.front()};
  size_t i = 0;
  while (i + 1 < cells.size()) {
    size_t best = i + 1;
    for (size_t j = i + 2; j < cells.size(); ++j) {
      const cv::Point d = cells[j] - cells[i];
      if (std::hypot(d.x, d.y) > max_cells) break;
      if (api::LineOfSight(traversable_, cells[i], cells[j])) best = j;
    }
    kept.push_back(cells[best]);
    i = best;
  }
  r.path.push_back(start_);
  for (size_t k = 1; k < kept.size(); ++k) r.path.push_back(Center(kept[k]));
  if (kept.size() == 1) r.path.push_back(Center(kept[0]));
  for (size_t k = 1; k < r.path.size(); ++k) r.length += (r.path[k] - r.path[k - 1]).norm();
  r.ok = true;
  return r;
}

}  // namespace zsn::agent
