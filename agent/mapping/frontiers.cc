#include "agent/mapping/frontiers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include <opencv2/imgproc.hpp>

namespace zsn::agent {
namespace {

// 8-connected Dijkstra over `mask` from one cell; metres.
cv::Mat PathLengths(const cv::Mat& mask, cv::Point start, double cell) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  cv::Mat dist(mask.size(), CV_32F, cv::Scalar(kInf));
  if (start.x < 0 || start.y < 0 || start.x >= mask.cols || start.y >= mask.rows) return dist;
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist.at<float>(start) = 0.0f;
  q.push({0.0f, start.y * mask.cols + start.x});
  const float s = static_cast<float>(cell), d = static_cast<float>(cell * std::sqrt(2.0));
  while (!q.empty()) {
    auto [c, idx] = q.top();
    q.pop();
    const int y = idx / mask.cols, x = idx % mask.cols;
    if (c > dist.at<float>(y, x)) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= mask.cols || ny >= mask.rows || !mask.at<uint8_t>(ny, nx)) continue;
        if (dx && dy && (!mask.at<uint8_t>(y, nx) || !mask.at<uint8_t>(ny, x))) continue;
        const float nc = c + ((dx && dy) ? d : s);
        if (nc < dist.at<float>(ny, nx)) {
          dist.at<float>(ny, nx) = nc;
          q.push({nc, ny * mask.cols + nx});
        }
      }
    }
  }
  return dist;
}

}  // namespace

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
  const cv::Mat& g = map.grid;
  const cv::Mat free = g == static_cast<int>(Cell::kFree);
  const cv::Mat unknown = g == static_cast<int>(Cell::kUnknown);
  cv::Mat unknown_near;
  cv::dilate(unknown, unknown_near, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
  const cv::Mat edge = free & unknown_near;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(edge, labels, stats, centroids, 8, CV_32S);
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
  const cv::Mat paths = PathLengths(traversable, start, map.resolution);
  const int reach = static_cast<int>(std::ceil(config.waypoint_search / map.resolution));
  std::vector<std::vector<cv::Point>> members(n);
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l > 0) members[l].push_back({x, y});
    }
  }
  std::vector<Frontier> out;
  for (int l = 1; l < n; ++l) {
    if (stats.at<int>(l, cv::CC_STAT_AREA) < config.min_cells) continue;
    Frontier f;
    f.cells = std::move(members[l]);
    const cv::Point2d c(centroids.at<double>(l, 0), centroids.at<double>(l, 1));
    f.centroid = map.Center({static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y))});
    // The reachable cell nearest the centroid, within the search radius of any frontier cell.
    double best = std::numeric_limits<double>::infinity();
    for (const cv::Point& m : f.cells) {
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          const cv::Point q(m.x + dx, m.y + dy);
          if (!map.InBounds(q) || !std::isfinite(paths.at<float>(q))) continue;
          if (dx * dx + dy * dy > reach * reach) continue;
          const double d = std::hypot(q.x - c.x, q.y - c.y);
          if (d < best) {
            best = d;
            f.waypoint_cell = q;
          }
        }
      }
    }
    if (f.waypoint_cell.x < 0) continue;
    f.waypoint = map.Center(f.waypoint_cell);
    f.path_length = paths.at<float>(f.waypoint_cell);
    out.push_back(std::move(f));
  }
  std::sort(out.begin(), out.end(), [](const Frontier& a, const Frontier& b) {
    return a.path_length < b.path_length || (a.path_length == b.path_length && a.cells.size() > b.cells.size());
  });
  return out;
}

}  // namespace zsn::agent
