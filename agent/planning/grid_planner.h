// Global paths on the agent's 2D map by grid search: one weighted Dijkstra
// from the robot over the traversable cells (core/grid_search.h), where each
// step costs its length times a clearance weight (1 far from obstacles, up to
// 1 + clearance_cost at the traversable edge), so paths keep to the middle of
// doorways and corridors. The same field gives the cost to every frontier and
// to every cell near a target at once; a path to any reached cell is read back
// from it and shortened by line-of-sight pulling on the traversable mask.
// Work is bounded by a cap on cells settled, never by time: the same inputs
// give the same paths on any machine under any load.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "agent/planning/path_planner.h"
#include "core/grid_search.h"

namespace zsn::agent {

struct GridPlannerConfig {
  double resolution = 0.1;       // m per cell
  double robot_radius = 0.18;    // m
  double clearance_cost = 2.0;   // extra weight on a cell at the traversable edge ...
  double clearance_range = 0.35; // ... falling linearly to none this far (m) beyond the robot radius
  size_t max_settled = 250000;   // work cap: cells settled per search (a 50 m x 50 m map is 250,000)
  double max_segment = 2.0;      // m: pulled segments are at most this long
};

// The clearance weight of every cell: `obstacle_distance` is the distance
// (cells, CV_32F, as cv::distanceTransform gives) from each cell to the nearest
// obstacle cell.
cv::Mat ClearanceWeight(const cv::Mat& obstacle_distance, const GridPlannerConfig& config);

class GridPlanner {
 public:
  // Searches from `start` (plan frame) over `traversable` (CV_8U, 255 where the
  // robot's centre may be) with per-cell `weight` (CV_32F, empty: all 1).
  // `origin`: plan coordinates of cell (0, 0)'s corner.
  GridPlanner(const cv::Mat& traversable, const cv::Mat& weight, const Eigen::Vector2d& origin,
              const Eigen::Vector2d& start, const GridPlannerConfig& config = {});

  bool start_ok() const { return start_ok_; }
  const api::DistanceField& field() const { return field_; }
  bool Reached(const cv::Point& cell) const { return field_.Reached(cell); }
  // Weighted cost (m) to a cell; +inf when unreached.
  double Cost(const cv::Point& cell) const;
  // The path to a goal in the plan frame, the start first and the goal's cell
  // centre last; a status when the goal is not reached.
  PlanResult PathTo(const Eigen::Vector2d& goal) const;
  PlanResult PathToCell(const cv::Point& goal) const;

  cv::Point ToCell(const Eigen::Vector2d& p) const;
  Eigen::Vector2d Center(const cv::Point& c) const;

 private:
  cv::Mat traversable_;
  Eigen::Vector2d origin_, start_;
  GridPlannerConfig config_;
  api::DistanceField field_;
  bool start_ok_ = false;
};

}  // namespace zsn::agent
