#include "agent/mapping/frontiers.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/grid_search.h"

namespace zsn::agent {

cv::Mat Traversable(const OccupancyMap& map, double robot_radius) {
  return Traversable(map.frame(), robot_radius);
}

cv::Mat Traversable(const MapFrame& map, double robot_radius) {
  cv::Mat t = Traversable(map.grid, map.resolution, robot_radius);
  if (!map.trail.empty()) t |= map.trail & (map.grid != static_cast<int>(Cell::kObstacle));
  return t;
}

cv::Mat Traversable(const cv::Mat& g, double resolution, double robot_radius) {
  const cv::Mat free = g == static_cast<int>(Cell::kFree);
  const cv::Mat not_obstacle = g != static_cast<int>(Cell::kObstacle);
  cv::Mat dist;
  cv::distanceTransform(not_obstacle, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const cv::Mat clear = dist > robot_radius / resolution;
  return free & clear;
}

std::vector<Frontier> FindFrontiers(const OccupancyMap& map, const api::Pose& robot, const FrontierConfig& config) {
  return FindFrontiers(map.frame(), robot, config);
}

std::vector<Frontier> FindFrontiers(const MapFrame& map, const api::Pose& robot, const FrontierConfig& config) {
  return FindFrontiers(map, Traversable(map, config.robot_radius), robot, config);
}

std::vector<Frontier> FindFrontiers(const MapFrame& map, const cv::Mat& traversable, const api::Pose& robot,
                                    const FrontierConfig& config) {
  // Start from the robot's cell, or the nearest traversable cell to it.
  const cv::Point robot_cell = map.ToCell(robot.x, robot.y);
  cv::Point start = robot_cell;
  if (!map.InBounds(start) || !traversable.at<uint8_t>(start)) {
    std::vector<cv::Point> cells;
    cv::findNonZero(traversable, cells);
    double best = std::numeric_limits<double>::infinity();
    for (const cv::Point& c : cells) {
      const double d = std::hypot(c.x - robot_cell.x, c.y - robot_cell.y);
      if (d < best) {
        best = d;
        start = c;
      }
    }
  }
  const api::DistanceField field = api::WeightedDistances(traversable, {start}, map.resolution);
  return FindFrontiersOnField(map, field.cost, config);
}

std::vector<Frontier> FindFrontiersOnField(const MapFrame& map, const cv::Mat& paths, const FrontierConfig& config) {
  const cv::Mat& g = map.grid;
  const cv::Mat free = g == static_cast<int>(Cell::kFree);
  const cv::Mat unknown = g == static_cast<int>(Cell::kUnknown);
  cv::Mat unknown_near;
  cv::dilate(unknown, unknown_near, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
  const cv::Mat edge = free & unknown_near;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(edge, labels, stats, centroids, 8, CV_32S);
  const int reach = static_cast<int>(std::ceil(config.waypoint_search / map.resolution));
  const cv::Mat disc =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * reach + 1, 2 * reach + 1));
  std::vector<std::vector<cv::Point>> members(n);
  for (int y = 0; y < labels.rows; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (row[x] > 0) members[row[x]].push_back({x, y});
    }
  }
  const cv::Rect whole(0, 0, g.cols, g.rows);
  std::vector<Frontier> out;
  for (int l = 1; l < n; ++l) {
    if (stats.at<int>(l, cv::CC_STAT_AREA) < config.min_cells) continue;
    Frontier f;
    f.cells = std::move(members[l]);
    const cv::Point2d c(centroids.at<double>(l, 0), centroids.at<double>(l, 1));
    f.centroid = map.Center({static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y))});
    // The reachable cell nearest the centroid within the search radius of any
    // frontier cell: the segment's cells dilated by a disc once, in its own
    // bounding box, then one scan of that box.
    const cv::Rect box(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                       stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
    const cv::Rect grown = cv::Rect(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) & whole;
    cv::Mat seeds = cv::Mat::zeros(grown.size(), CV_8U);
    for (const cv::Point& m : f.cells) seeds.at<uint8_t>(m - grown.tl()) = 255;
    cv::Mat near;
    cv::dilate(seeds, near, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    double best = std::numeric_limits<double>::infinity();
    for (int y = 0; y < near.rows; ++y) {
      const uint8_t* nr = near.ptr<uint8_t>(y);
      const float* pr = paths.ptr<float>(y + grown.y) + grown.x;
      for (int x = 0; x < near.cols; ++x) {
        if (!nr[x] || !std::isfinite(pr[x])) continue;
        const cv::Point q(x + grown.x, y + grown.y);
        const double d = std::hypot(q.x - c.x, q.y - c.y);
        if (d < best) {
          best = d;
          f.waypoint_cell = q;
        }
      }
    }
    if (f.waypoint_cell.x < 0) continue;
    f.waypoint = map.Center(f.waypoint_cell);
    f.path_length = paths.at<float>(f.waypoint_cell);
    out.push_back(std::move(f));
  }
  std::sort(out.begin(), out.end(), [](const Frontier& a, const Frontier& b) {
    if (a.path_length != b.path_length) return a.path_length < b.path_length;
    if (a.cells.size() != b.cells.size()) return a.cells.size() > b.cells.size();
    return a.cells.front().y < b.cells.front().y ||
           (a.cells.front().y == b.cells.front().y && a.cells.front().x < b.cells.front().x);
  });
  return out;
}

std::optional<size_t> FrontierNear(const std::vector<Frontier>& frontiers, const MapFrame& map,
                                   const Eigen::Vector2d& point, double max_distance) {
  std::optional<size_t> best;
  double best_d = max_distance;
  for (size_t i = 0; i < frontiers.size(); ++i) {
    for (const cv::Point& cell : frontiers[i].cells) {
      const double d = (map.Center(cell) - point).norm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
  }
  return best;
}

}  // namespace zsn::agent
