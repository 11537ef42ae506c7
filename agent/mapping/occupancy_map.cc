#include "agent/mapping/occupancy_map.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "agent/perception/detector.h"
#include "core/error.h"

namespace zsn::agent {
namespace {

// The octree, with OcTree::updateNode's recursive part reachable: where the
// band's log-odds already tell that the update changes the leaf (none yet, or
// one off the bound the update pushes toward), the search updateNode starts
// with (its early abort) is not needed.
class BandTree : public octomap::OcTree {
 public:
  explicit BandTree(double resolution) : octomap::OcTree(resolution) {}
  // updateNode(key, log_odds_update, lazy_eval = true) past its early abort.
  octomap::OcTreeNode* UpdateChanging(const octomap::OcTreeKey& key, float update) {
    bool created_root = false;
    if (root == nullptr) {
      root = new octomap::OcTreeNode();
      ++tree_size;
      created_root = true;
    }
    return updateNodeRecurs(root, created_root, key, 0, update, true);
  }
};

}  // namespace

struct OccupancyMap::Impl {
  OccupancyMapConfig config;
  BandTree tree;
  cv::Mat grid;
  cv::Mat trail;  // 255 where the robot's centre has been
  cv::Point last_visited{-1, -1};
  cv::Mat bumps;  // 255 where the robot was stopped by something: obstacles whatever the octree says
  Eigen::Vector2d origin;
  cv::Rect known;  // bounding box of every cell written so far
  cv::Rect dirty;  // cells whose voxels changed since the 2D grid was last projected
  void Touch(const cv::Rect& r) { known = known.empty() ? r : (known | r); }
  explicit Impl(const OccupancyMapConfig& c) : config(c), tree(c.resolution) {}

  // The incremental projection (config.incremental). The height band is the
  // voxel levels the projection reads; each band voxel over the grid keeps its
  // log-odds here (NaN: no leaf yet), as the tree holds it.
  int n = 0;                                   // grid side, cells
  int levels = 0;                              // band levels
  octomap::key_type key_x0 = 0, key_y0 = 0, key_z0 = 0;  // the voxel of cell (0, 0), the band's lowest level
  std::vector<uint8_t> floor_level;            // per band level: the floor (free whatever its voxel says)
  std::vector<float> band;                     // [level][row][col] log-odds
  std::vector<uint8_t> known_count;            // per cell: band voxels with a leaf
  std::vector<uint8_t> occupied_count;         // per cell: occupied band voxels above the floor
  mutable std::vector<int> pending;            // cells whose counts changed since they were written
  mutable std::vector<uint8_t> is_pending;
  float hit = 0, miss = 0, clamp_min = 0, clamp_max = 0, occupied_at = 0;  // the tree's log-odds settings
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
  if (config.incremental) InitBand();
}

void OccupancyMap::InitBand() {
  Impl& m = *impl_;
  const OccupancyMapConfig& c = m.config;
  octomap::OcTree& t = m.tree;
  m.n = m.grid.cols;
  // The band: the levels the projection's box query reaches that pass its
  // height test (see Project), with the same conversions.
  octomap::OcTreeKey lo, hi;
  if (!t.coordToKeyChecked(octomap::point3d(0.0f, 0.0f, -0.05f), lo) ||
      !t.coordToKeyChecked(octomap::point3d(0.0f, 0.0f, static_cast<float>(c.robot_height)), hi)) {
    throw Error("occupancy map: the height band is outside the octree");
  }
  const double half = 0.5 * t.getResolution();
  int first = -1;
  for (int k = lo[2]; k <= hi[2]; ++k) {
    const double z = t.keyToCoord(static_cast<octomap::key_type>(k));
    if (z + half < -0.05 || z - half > c.robot_height) continue;
    if (first < 0) first = k;
    if (k != first + static_cast<int>(m.floor_level.size())) throw Error("occupancy map: the height band has a gap");
    m.floor_level.push_back(z < c.min_obstacle_z);
  }
  if (first < 0) throw Error("occupancy map: the height band holds no voxel level");
  m.key_z0 = static_cast<octomap::key_type>(first);
  m.levels = static_cast<int>(m.floor_level.size());
  // The voxel column of a cell: the projection maps a voxel to the cells its
  // square covers; on this grid (edges on multiples of the resolution) that is
  // one cell, the same for every column: check both ends of both axes.
  const Eigen::Vector2d c0 = Center(cv::Point(0, 0));
  m.key_x0 = t.coordToKey(c0.x());
  m.key_y0 = t.coordToKey(c0.y());
  for (int i : {0, m.n - 1}) {
    const double x = t.keyToCoord(static_cast<octomap::key_type>(m.key_x0 + i));
    const double y = t.keyToCoord(static_cast<octomap::key_type>(m.key_y0 + i));
    if (ToCell(x - half + 1e-6, y - half + 1e-6) != cv::Point(i, i) ||
        ToCell(x + half - 1e-6, y + half - 1e-6) != cv::Point(i, i)) {
      throw Error("occupancy map: the grid's cells are not the octree's voxel columns");
    }
  }
  const size_t cells = static_cast<size_t>(m.n) * m.n;
  m.band.assign(cells * m.levels, std::numeric_limits<float>::quiet_NaN());
  m.known_count.assign(cells, 0);
  m.occupied_count.assign(cells, 0);
  m.is_pending.assign(cells, 0);
  m.hit = static_cast<float>(t.getProbHitLog());
  m.miss = static_cast<float>(t.getProbMissLog());
  m.clamp_min = static_cast<float>(t.getClampingThresMinLog());
  m.clamp_max = static_cast<float>(t.getClampingThresMaxLog());
  m.occupied_at = static_cast<float>(t.getOccupancyThresLog());
}

void OccupancyMap::Update(const void* key, bool occupied) {
  Impl& m = *impl_;
  const auto& k = *static_cast<const octomap::OcTreeKey*>(key);
  if (!m.config.incremental) {
    m.tree.updateNode(k, occupied, true);
    return;
  }
  const int x = static_cast<int>(k[0]) - static_cast<int>(m.key_x0);
  const int y = static_cast<int>(k[1]) - static_cast<int>(m.key_y0);
  const int level = static_cast<int>(k[2]) - static_cast<int>(m.key_z0);
  if (x < 0 || y < 0 || x >= m.n || y >= m.n || level < 0 || level >= m.levels) {
    m.tree.updateNode(k, occupied, true);  // outside the band: the projection never reads it
    return;
  }
  const size_t cell = static_cast<size_t>(y) * m.n + x;
  float& v = m.band[static_cast<size_t>(level) * m.n * m.n + cell];
  const float update = occupied ? m.hit : m.miss;
  const bool had = !std::isnan(v);
  // OcTree::updateNode's own early abort (a leaf at the bound the update
  // pushes toward does not change), told by the band, not by a search.
  if (had && ((update >= 0 && v >= m.clamp_max) || (update <= 0 && v <= m.clamp_min))) return;
  const bool was_occupied = had && v >= m.occupied_at;
  const octomap::OcTreeNode* node = m.tree.UpdateChanging(k, update);
  v = node->getLogOdds();
  const bool now_occupied = m.tree.isNodeOccupied(node);
  if (!had) ++m.known_count[cell];
  if (!m.floor_level[level] && was_occupied != now_occupied) {
    m.occupied_count[cell] = static_cast<uint8_t>(m.occupied_count[cell] + (now_occupied ? 1 : -1));
  }
  if ((!had || was_occupied != now_occupied) && !m.is_pending[cell]) {
    m.is_pending[cell] = 1;
    m.pending.push_back(static_cast<int>(cell));
  }
}

void OccupancyMap::ApplyPending(const cv::Rect& window) const {
  Impl& m = *impl_;
  size_t kept = 0;
  for (const int cell : m.pending) {
    const int x = cell % m.n, y = cell / m.n;
    if (!window.contains(cv::Point(x, y))) {  // as re-projecting: a cell outside the window waits for one
      m.pending[kept++] = cell;
      continue;
    }
    m.is_pending[cell] = 0;
    uint8_t& g = m.grid.at<uint8_t>(y, x);
    if (m.occupied_count[cell] > 0 || m.bumps.at<uint8_t>(y, x)) {
      g = static_cast<uint8_t>(Cell::kObstacle);
    } else if (m.known_count[cell] > 0) {
      g = static_cast<uint8_t>(Cell::kFree);
    }
  }
  m.pending.resize(kept);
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
  const api::BackProjector back_project(o.pose, s);
  for (int r = step / 2; r < o.depth.height; r += step) {
    for (int c = step / 2; c < o.depth.width; c += step) {
      const double z = o.depth.at(r, c);
      if (z <= s.min_depth + 1e-3 || z >= s.max_depth - 1e-3) continue;  // clamped: no surface at a known depth
      out.push_back(back_project(r, c, z));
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
  const api::BackProjector back_project(o.pose, s);
  for (int r = step / 2; r < o.depth.height; r += step) {
    for (int col = step / 2; col < o.depth.width; col += step) {
      const double z = o.depth.at(r, col);
      if (z <= too_near) continue;
      const Eigen::Vector3d p = back_project(r, col, z);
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
  for (const auto& k : free_cells) Update(&k, false);
  if (c.incremental) {
    // OcTree::insertPointCloud(hits, eye, -1, lazy, discretize), its updates
    // one by one.
    octomap::KeySet free_keys, occupied_keys;
    m.tree.computeDiscreteUpdate(hits, eye, free_keys, occupied_keys, -1.0);
    for (const auto& k : free_keys) Update(&k, false);
    for (const auto& k : occupied_keys) Update(&k, true);
  } else {
    m.tree.insertPointCloud(hits, eye, -1.0, true, true);
  }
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
  cv::Rect window = impl_->dirty;
  impl_->dirty = cv::Rect();
  if (!impl_->config.incremental) {
    Project(window);
    return;
  }
  window &= cv::Rect(0, 0, impl_->grid.cols, impl_->grid.rows);
  if (window.empty()) return;
  impl_->Touch(window);
  ApplyPending(window);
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
