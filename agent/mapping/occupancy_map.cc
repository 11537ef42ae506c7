#include "agent/mapping/occupancy_map.h"

#include <octomap/OcTree.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "agent/perception/detector.h"

namespace zsn::agent {

struct OccupancyMap::Impl {
  OccupancyMapConfig config;
  octomap::OcTree tree;
  cv::Mat grid;
  cv::Mat trail;  // 255 where the robot's centre has been
  cv::Point last_visited{-1, -1};
  cv::Mat bumps;  // 255 where the robot was stopped by something: obstacles whatever the octree says
  Eigen::Vector2d origin;
  cv::Rect known;  // bounding box of every cell written so far
  cv::Rect dirty;  // cells whose voxels changed since the 2D grid was last projected
  void Touch(const cv::Rect& r) { known = known.empty() ? r : (known | r); }
  explicit Impl(const OccupancyMapConfig& c) : config(c), tree(c.resolution) {}
};

OccupancyMap::OccupancyMap(const api::Pose& start, const OccupancyMapConfig& config)
    : impl_(std::make_unique<Impl>(config)) {
  const int n = static_cast<int>(std::ceil(config.size / config.resolution));
  impl_->grid = cv::Mat(n, n, CV_8U, cv::Scalar(static_cast<int>(Cell::kUnknown)));
  impl_->bumps = cv::Mat::zeros(n, n, CV_8U);
  impl_->trail = cv::Mat::zeros(n, n, CV_8U);
  // Align cell edges with multiples of the resolution so the octree's voxels
  // fall on whole cells.
  const double r = config.resolution;
  impl_->origin = Eigen::Vector2d(std::floor((start.x - 0.5 * config.size) / r) * r,
                                  std::floor((start.y - 0.5 * config.size) / r) * r);
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

const OccupancyMapConfig& OccupancyMap::config() const { return impl_->config; }
const cv::Mat& OccupancyMap::grid() const {
  Flush();
  return impl_->grid;
}
MapFrame OccupancyMap::frame() const {
  Flush();
  return MapFrame{impl_->grid, impl_->trail, impl_->origin, impl_->config.resolution};
}

void OccupancyMap::MarkVisited(const api::Pose& pose) {
  Impl& m = *impl_;
  const cv::Point c = ToCell(pose.x, pose.y);
  if (!InBounds(c)) return;
  if (m.last_visited.x >= 0) {
    cv::line(m.trail, m.last_visited, c, cv::Scalar(255), 1, cv::LINE_8);
  }
  m.trail.at<uint8_t>(c) = 255;
  m.Touch(cv::Rect(c, cv::Size(1, 1)));
  m.last_visited = c;
}
Eigen::Vector2d OccupancyMap::origin() const { return impl_->origin; }
cv::Rect OccupancyMap::known_bounds() const {
  Flush();
  return impl_->known;
}
size_t OccupancyMap::octree_leaves() const { return impl_->tree.getNumLeafNodes(); }

cv::Point OccupancyMap::ToCell(double x, double y) const {
  const double r = impl_->config.resolution;
  return cv::Point(static_cast<int>(std::floor((x - impl_->origin.x()) / r)),
                   static_cast<int>(std::floor((y - impl_->origin.y()) / r)));
}

Eigen::Vector2d OccupancyMap::Center(const cv::Point& c) const {
  const double r = impl_->config.resolution;
  return impl_->origin + Eigen::Vector2d((c.x + 0.5) * r, (c.y + 0.5) * r);
}

bool OccupancyMap::InBounds(const cv::Point& c) const {
  return c.x >= 0 && c.y >= 0 && c.x < impl_->grid.cols && c.y < impl_->grid.rows;
}

std::vector<Eigen::Vector3d> OccupancyMap::PointCloud(const api::Observation& o, const api::SensorSpec& s, int stride) {
  std::vector<Eigen::Vector3d> out;
  const int step = std::max(1, stride);
  for (int r = step / 2; r < o.depth.height; r += step) {
    for (int c = step / 2; c < o.depth.width; c += step) {
      const double z = o.depth.at(r, c);
      if (z <= s.min_depth + 1e-3 || z >= s.max_depth - 1e-3) continue;  // clamped: no surface at a known depth
      out.push_back(BackProject(o.pose, s, r, c, z));
    }
  }
  return out;
}

void OccupancyMap::Integrate(const api::Observation& o, const api::SensorSpec& s) {
  Impl& m = *impl_;
  const OccupancyMapConfig& c = m.config;
  const octomap::point3d eye(static_cast<float>(o.pose.x), static_cast<float>(o.pose.y),
                             static_cast<float>(s.camera_height));
  // The depth contract (sim/api/types.h): readings are clamped to the sensor's
  // range. A far reading (at max_range or beyond) says only that the ray is
  // free that far: it clears space and marks no hit. A too-near reading (at
  // min_depth) says something stands nearer than min_depth on that ray, at an
  // unknown distance: it is skipped, neither clearing space nor marking a hit
  // (collisions mark what blocks the robot there).
  const double too_near = s.min_depth + 1e-3;
  // A ray that rises from an eye at the top of the height band stays above it:
  // nothing it shows reaches the 2D map, so it is not cast (half the frame).
  const double band_top = c.robot_height - 0.5 * c.resolution;
  const bool eye_at_top = s.camera_height >= band_top;
  octomap::Pointcloud hits;
  octomap::KeySet free_cells;
  const int step = std::max(1, c.stride);
  double reach = 0.0;  // how far from the eye (x or y) this frame's rays go
  for (int r = step / 2; r < o.depth.height; r += step) {
    for (int col = step / 2; col < o.depth.width; col += step) {
      const double z = o.depth.at(r, col);
      if (z <= too_near) continue;
      const Eigen::Vector3d p = BackProject(o.pose, s, r, col, z);
      if (eye_at_top && p.z() > s.camera_height) continue;
      reach = std::max({reach, std::abs(p.x() - o.pose.x), std::abs(p.y() - o.pose.y)});
      const octomap::point3d end(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
      if (z < c.max_range) {
        hits.push_back(end);
      } else {
        octomap::KeyRay ray;
        if (m.tree.computeRayKeys(eye, end, ray)) {
          for (const auto& k : ray) free_cells.insert(k);
        }
      }
    }
  }
  // Lazy updates and no updateInnerOccupancy(): the projection reads only
  // leaves (their own log-odds), so the inner nodes' summaries are never needed,
  // and refreshing them walked the whole tree every frame.
  for (const auto& k : free_cells) m.tree.updateNode(k, false, true);
  m.tree.insertPointCloud(hits, eye, -1.0, true, true);
  if (c.project_window) {
    // Only voxels within `reach` of the eye changed: re-project that square
    // (with a margin of two voxels), clipped to the map.
    const double margin = reach + 2.0 * c.resolution;
    const cv::Rect window(ToCell(o.pose.x - margin, o.pose.y - margin),
                          ToCell(o.pose.x + margin, o.pose.y + margin) + cv::Point(1, 1));
    m.dirty = m.dirty.empty() ? window : (m.dirty | window);
  } else {
    m.dirty = cv::Rect(0, 0, m.grid.cols, m.grid.rows);
  }
}

void OccupancyMap::MarkBump(const api::Pose& pose, double robot_radius) {
  Impl& m = *impl_;
  const double r = robot_radius + 0.5 * m.config.resolution;
  for (int i = -6; i <= 6; ++i) {  // every 5 degrees: about 2 cm apart, no cell skipped
    const double a = pose.yaw + i * (M_PI / 36.0);
    const cv::Point cell = ToCell(pose.x + r * std::cos(a), pose.y + r * std::sin(a));
    if (!InBounds(cell)) continue;
    m.bumps.at<uint8_t>(cell) = 255;
    m.grid.at<uint8_t>(cell) = static_cast<uint8_t>(Cell::kObstacle);
    m.Touch(cv::Rect(cell, cv::Size(1, 1)));
  }
}

void OccupancyMap::MarkCollision(const api::Pose& before, const api::Pose& after, double robot_radius,
                                 double min_slide) {
  const double dx = after.x - before.x, dy = after.y - before.y;
  if (std::hypot(dx, dy) < min_slide) {
    MarkBump(after, robot_radius);
    return;
  }
  const double along = std::atan2(dy, dx);
  const double side = std::remainder(after.yaw - along, 2.0 * M_PI) >= 0.0 ? 1.0 : -1.0;
  api::Pose contact = after;
  contact.yaw = along + side * M_PI / 2.0;
  MarkBump(contact, robot_radius);
}

void OccupancyMap::Flush() const {
  if (impl_->dirty.empty()) return;
  const cv::Rect window = impl_->dirty;
  impl_->dirty = cv::Rect();
  Project(window);
}

void OccupancyMap::Project(cv::Rect window) const {
  Impl& m = *impl_;
  const OccupancyMapConfig& c = m.config;
  cv::Mat& g = m.grid;
  window &= cv::Rect(0, 0, g.cols, g.rows);
  if (window.empty()) return;
  m.Touch(window);
  // Project the octree's known voxels inside the robot's height band (and the
  // floor below it) onto the 2D map: an occupied voxel in the band makes an
  // obstacle; a free voxel, or a floor hit, makes a free cell unless an
  // obstacle is there. Only the leaves meeting the window are visited (an
  // octree box query), and only the window's cells written: the same cells as
  // projecting the whole tree, since nothing outside the window changed.
  cv::Mat obstacle = cv::Mat::zeros(window.size(), CV_8U), free = cv::Mat::zeros(window.size(), CV_8U);
  const Eigen::Vector2d lo_xy = Center(window.tl()), hi_xy = Center(window.br() - cv::Point(1, 1));
  const octomap::point3d box_min(static_cast<float>(lo_xy.x()), static_cast<float>(lo_xy.y()), -0.05f);
  const octomap::point3d box_max(static_cast<float>(hi_xy.x()), static_cast<float>(hi_xy.y()),
                                 static_cast<float>(c.robot_height));
  for (auto it = m.tree.begin_leafs_bbx(box_min, box_max), end = m.tree.end_leafs_bbx(); it != end; ++it) {
    const double z = it.getZ();
    const double half = 0.5 * it.getSize();
    if (z + half < -0.05 || z - half > c.robot_height) continue;
    const bool occupied = m.tree.isNodeOccupied(*it);
    const bool floor = z < c.min_obstacle_z;
    const cv::Point lo = ToCell(it.getX() - half + 1e-6, it.getY() - half + 1e-6);
    const cv::Point hi = ToCell(it.getX() + half - 1e-6, it.getY() + half - 1e-6);
    for (int y = std::max(window.y, lo.y); y <= std::min(window.y + window.height - 1, hi.y); ++y) {
      for (int x = std::max(window.x, lo.x); x <= std::min(window.x + window.width - 1, hi.x); ++x) {
        if (occupied && !floor) obstacle.at<uint8_t>(y - window.y, x - window.x) = 255;
        else free.at<uint8_t>(y - window.y, x - window.x) = 255;  // free space, or the floor itself
      }
    }
  }
  cv::Mat view = g(window);
  view.setTo(static_cast<int>(Cell::kFree), free);
  view.setTo(static_cast<int>(Cell::kObstacle), obstacle);
  view.setTo(static_cast<int>(Cell::kObstacle), m.bumps(window));
}

std::string OctomapVersion() { return ZSN_OCTOMAP_VERSION; }

}  // namespace zsn::agent
