// Frontiers: the boundary between explored free space and unknown space on the
// agent's 2D map, clustered into segments (8-connected) of a minimum size, each
// with a waypoint: the cell of the segment's neighbourhood that the robot can
// reach (on the obstacle map inflated by its radius) nearest the segment's
// centroid, and the path length to it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "agent/mapping/occupancy_map.h"

namespace zsn::agent {

struct Frontier {
  std::vector<cv::Point> cells;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // plan frame
  cv::Point waypoint_cell{-1, -1};
  Eigen::Vector2d waypoint = Eigen::Vector2d::Zero();   // plan frame
  double path_length = 0.0;  // from the robot, on the inflated map, m
  size_t size() const { return cells.size(); }
};

struct FrontierConfig {
  int min_cells = 5;          // 0.5 m at 0.1 m cells
  double robot_radius = 0.18;
  double waypoint_search = 1.0;  // m around the centroid for a reachable cell
};

// Cells the robot's centre may occupy on the agent's map: explored free and at
// least the robot radius from obstacle cells (planning stays in known space).
cv::Mat Traversable(const OccupancyMap& map, double robot_radius);

// Frontier segments with reachable waypoints, nearest path first; segments
// without a reachable waypoint are left out.
std::vector<Frontier> FindFrontiers(const OccupancyMap& map, const api::Pose& robot, const FrontierConfig& config = {});

}  // namespace zsn::agent
