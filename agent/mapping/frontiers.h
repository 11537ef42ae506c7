// Frontiers: the boundary between explored free space and unknown space on the
// agent's 2D map, clustered into segments (8-connected) of a minimum size, each
// with a waypoint: the cell of the segment's neighbourhood that the robot can
// reach (on the obstacle map inflated by its radius) nearest the segment's
// centroid, and the path length to it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "agent/mapping/occupancy_map.h"

namespace zsn::agent {

struct Frontier {
  std::vector<cv::Point> cells;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // plan frame
  cv::Point waypoint_cell{-1, -1};
  Eigen::Vector2d waypoint = Eigen::Vector2d::Zero();   // plan frame
  double path_length = 0.0;  // from the robot, on the inflated map, m
  double initial_turn = 0.0; // rad the robot must turn to set off on its path (filled by the caller that knows the path)
  size_t size() const { return cells.size(); }
};

struct FrontierConfig {
  int min_cells = 5;          // 0.5 m at 0.1 m cells
  double robot_radius = 0.18;
  double waypoint_search = 1.0;  // m around the centroid for a reachable cell
};

// Cells the robot's centre may occupy on the agent's map: explored free cells
// whose centre is more than the robot radius from every obstacle cell's centre
// (obstacle cells are whole cells around surfaces that lie anywhere inside
// them, so this keeps about the radius from the surface), plus the robot's
// trail where it is not an obstacle. Planning stays in known space.
cv::Mat Traversable(const OccupancyMap& map, double robot_radius);
cv::Mat Traversable(const MapFrame& map, double robot_radius);
cv::Mat Traversable(const cv::Mat& grid, double resolution, double robot_radius);

// Frontier segments with reachable waypoints, nearest path first; segments
// without a reachable waypoint are left out.
// The search starts at the robot's cell, or, when that is not traversable
// (pressed against furniture), at the traversable cell nearest to it.
std::vector<Frontier> FindFrontiers(const OccupancyMap& map, const api::Pose& robot, const FrontierConfig& config = {});
std::vector<Frontier> FindFrontiers(const MapFrame& map, const api::Pose& robot, const FrontierConfig& config = {});
// The same over a given traversable mask (config.robot_radius unused).
std::vector<Frontier> FindFrontiers(const MapFrame& map, const cv::Mat& traversable, const api::Pose& robot,
                                    const FrontierConfig& config = {});
// The same with the path costs from the robot already known (`paths`: CV_32F,
// metres or weighted metres, +inf unreachable, as a planner's distance field):
// waypoints are reachable cells and `path_length` is read off `paths`.
std::vector<Frontier> FindFrontiersOnField(const MapFrame& map, const cv::Mat& paths, const FrontierConfig& config);

// The frontier with a cell nearest `point` (cells of `map`), if that cell is
// within `max_distance` m: how a goal chosen earlier is found again among
// newly found frontiers (a segment grows and splits as the robot nears it, so
// its centroid moves).
std::optional<size_t> FrontierNear(const std::vector<Frontier>& frontiers, const MapFrame& map,
                                   const Eigen::Vector2d& point, double max_distance);

}  // namespace zsn::agent
