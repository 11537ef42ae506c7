#include "agent/mapping/occupancy_map.h"

#include <octomap/OcTree.h>

#include <cmath>

#include "agent/perception/detector.h"

namespace zsn::agent {

struct OccupancyMap::Impl {
  OccupancyMapConfig config;
  octomap::OcTree tree;
  cv::Mat grid;
  Eigen::Vector2d origin;
  explicit Impl(const OccupancyMapConfig& c) : config(c), tree(c.resolution) {}
};

OccupancyMap::OccupancyMap(const api::Pose& start, const OccupancyMapConfig& config)
    : impl_(std::make_unique<Impl>(config)) {
  const int n = static_cast<int>(std::ceil(config.size / config.resolution));
  impl_->grid = cv::Mat(n, n, CV_8U, cv::Scalar(static_cast<int>(Cell::kUnknown)));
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
const cv::Mat& OccupancyMap::grid() const { return impl_->grid; }
Eigen::Vector2d OccupancyMap::origin() const { return impl_->origin; }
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
      if (z <= 0.0) continue;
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
  // Far readings are clamped at the sensor's maximum: they only clear space.
  octomap::Pointcloud hits;
  octomap::KeySet free_cells;
  const int step = std::max(1, c.stride);
  for (int r = step / 2; r < o.depth.height; r += step) {
    for (int col = step / 2; col < o.depth.width; col += step) {
      const double z = o.depth.at(r, col);
      const Eigen::Vector3d p = BackProject(o.pose, s, r, col, z);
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
  for (const auto& k : free_cells) m.tree.updateNode(k, false, true);
  m.tree.insertPointCloud(hits, eye, -1.0, true, true);
  m.tree.updateInnerOccupancy();

  // Project the octree's known voxels inside the robot's height band (and the
  // floor below it) onto the 2D map: an occupied voxel in the band makes an
  // obstacle; a free voxel, or a floor hit, makes a free cell unless an
  // obstacle is there.
  cv::Mat& g = m.grid;
  cv::Mat obstacle = cv::Mat::zeros(g.size(), CV_8U), free = cv::Mat::zeros(g.size(), CV_8U);
  for (auto it = m.tree.begin_leafs(), end = m.tree.end_leafs(); it != end; ++it) {
    const double z = it.getZ();
    const double half = 0.5 * it.getSize();
    if (z + half < -0.05 || z - half > c.robot_height) continue;
    const bool occupied = m.tree.isNodeOccupied(*it);
    const bool floor = z < c.min_obstacle_z;
    const cv::Point lo = ToCell(it.getX() - half + 1e-6, it.getY() - half + 1e-6);
    const cv::Point hi = ToCell(it.getX() + half - 1e-6, it.getY() + half - 1e-6);
    for (int y = std::max(0, lo.y); y <= std::min(g.rows - 1, hi.y); ++y) {
      for (int x = std::max(0, lo.x); x <= std::min(g.cols - 1, hi.x); ++x) {
        if (occupied && !floor) obstacle.at<uint8_t>(y, x) = 255;
        else free.at<uint8_t>(y, x) = 255;  // free space, or the floor itself
      }
    }
  }
  g.setTo(static_cast<int>(Cell::kFree), free);
  g.setTo(static_cast<int>(Cell::kObstacle), obstacle);
}

}  // namespace zsn::agent
