// The agent's own map, built only from what it observes: depth frames become a
// strided point cloud (Eigen), inserted with ray casting into an OctoMap at
// 0.1 m; the octree is projected onto one 2D map frame (0.1 m cells, fixed to
// the plan axes, centred on the episode's start) as obstacle, explored-free and
// unknown cells. OctoMap stays inside this module (pimpl).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "sim/api/types.h"

namespace zsn::agent {

struct OccupancyMapConfig {
  double resolution = 0.1;     // m, octree and 2D cells
  double size = 48.0;          // m, side of the square 2D map
  int stride = 4;              // depth pixels sampled every stride rows and columns
  double robot_height = 0.88;  // obstacles are what lies between min_obstacle_z and this
  double min_obstacle_z = 0.15;
  double max_range = 4.9;      // depth beyond this (clamped far readings) only clears space
  bool project_window = true;  // re-project only the square a frame's rays reach (false: the whole octree)
  // Keep the 2D grid from the octree's changes as they are made: a column
  // count of the height band's known and occupied voxels per cell, and the
  // band's log-odds beside the tree (they tell OcTree::updateNode's early
  // abort, at a clamping bound, without its search; the tree is updated past
  // it). false: re-project the octree's
  // leaves in the window when the grid is read (the reference; the same grid,
  // cell for cell, a test checks).
  bool incremental = true;
};

enum class Cell : uint8_t { kUnknown = 0, kFree = 1, kObstacle = 2 };

// A 2D grid of Cell values placed in the plan frame: row = y, col = x, cell
// (0, 0)'s corner at `origin`. What the map algorithms (frontiers, planning)
// read, so they can also run on grids made by hand.
struct MapFrame {
  cv::Mat grid;   // CV_8U of Cell values
  cv::Mat trail;  // CV_8U, 255 where the robot's centre has been (may be empty)
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double resolution = 0.1;

  cv::Point ToCell(double x, double y) const {
    return cv::Point(static_cast<int>(std::floor((x - origin.x()) / resolution)),
                     static_cast<int>(std::floor((y - origin.y()) / resolution)));
  }
  Eigen::Vector2d Center(const cv::Point& c) const {
    return origin + Eigen::Vector2d((c.x + 0.5) * resolution, (c.y + 0.5) * resolution);
  }
  bool InBounds(const cv::Point& c) const { return c.x >= 0 && c.y >= 0 && c.x < grid.cols && c.y < grid.rows; }
  // The part of the frame inside `cells` (clipped), sharing its memory, with
  // the origin moved so plan coordinates stay the same.
  MapFrame Crop(cv::Rect cells) const {
    cells &= cv::Rect(0, 0, grid.cols, grid.rows);
    MapFrame f{grid(cells), trail.empty() ? trail : trail(cells), origin + Eigen::Vector2d(cells.x, cells.y) * resolution,
               resolution};
    return f;
  }
};

class OccupancyMap {
 public:
  OccupancyMap(const api::Pose& origin, const OccupancyMapConfig& config = {});
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  // Inserts one frame seen from observation.pose.
  void Integrate(const api::Observation& observation, const api::SensorSpec& sensor);
  // A bump: the robot at `pose` tried to move forward and was stopped, so
  // something it cannot see (too low or too close for the camera) stands just
  // ahead of its body. The cells on a 60-degree arc at the body's front become
  // obstacles and stay so, whatever later frames show (a contact is certain).
  void MarkBump(const api::Pose& pose, double robot_radius);
  // A forward step that collided, from `before` to `after`: stopped (moved
  // under `min_slide` m), the bump is ahead (MarkBump); slid along something,
  // that thing lies across the slide on the heading's side, so the arc is
  // marked there, not ahead (where the way is open: the robot went on).
  void MarkCollision(const api::Pose& before, const api::Pose& after, double robot_radius, double min_slide = 0.1);
  // The robot's centre is at `pose`: its cell, and the line from the last
  // visited one, are on its trail (passable, whatever the clearance looks like).
  void MarkVisited(const api::Pose& pose);

  const OccupancyMapConfig& config() const;
  // CV_8U of Cell values; row = y, col = x, cell (0, 0) at origin().
  const cv::Mat& grid() const;
  MapFrame frame() const;
  Eigen::Vector2d origin() const;  // plan coordinates of cell (0, 0)'s corner
  cv::Point ToCell(double x, double y) const;
  Eigen::Vector2d Center(const cv::Point& cell) const;
  bool InBounds(const cv::Point& cell) const;
  size_t octree_leaves() const;
  // The bounding box (cells) of everything written so far (frames, bumps, the
  // trail): outside it every cell is unknown. Empty before the first write.
  cv::Rect known_bounds() const;

  // The strided point cloud of a frame in the plan frame (for tests and for
  // other maps): one point per sampled pixel with a depth reading.
  static std::vector<Eigen::Vector3d> PointCloud(const api::Observation& observation, const api::SensorSpec& sensor,
                                                 int stride);

 private:
  // The 2D grid is projected lazily: frames only mark the square their rays
  // reached, and the union of those squares is re-projected when the grid is
  // next read (a planner reads it every few steps, not every frame).
  void Flush() const;
  void Project(cv::Rect window) const;
  void InitBand();
  void Update(const void* key, bool occupied);  // an octomap::OcTreeKey
  void ApplyPending(const cv::Rect& window) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The OctoMap version built against (from its CMake package), for run.json.
std::string OctomapVersion();

}  // namespace zsn::agent
