#include "sim/nav/nav_grid.h"

#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/grid_search.h"

namespace zsn::sim {
namespace {

constexpr int kShift = 4;

cv::Point Sub(const scenes::GridSpec& g, double x, double y) {
  return cv::Point(static_cast<int>(std::lround(((x - g.origin.x()) / g.cell - 0.5) * (1 << kShift))),
                   static_cast<int>(std::lround(((y - g.origin.y()) / g.cell - 0.5) * (1 << kShift))));
}

// Draws a triangle's footprint (filled, and its edges for vertical faces).
void DrawTriangle(cv::Mat& m, const scenes::GridSpec& g, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                  const Eigen::Vector3f& c) {
  const cv::Point pts[3] = {Sub(g, a.x(), a.y()), Sub(g, b.x(), b.y()), Sub(g, c.x(), c.y())};
  cv::fillConvexPoly(m, pts, 3, cv::Scalar(255), cv::LINE_8, kShift);
  for (int k = 0; k < 3; ++k) cv::line(m, pts[k], pts[(k + 1) % 3], cv::Scalar(255), 1, cv::LINE_8, kShift);
}

// Cells on the segment from p to q, p excluded.
bool LineClear(const cv::Mat& blocked, const cv::Mat& ignore, cv::Point p, cv::Point q) {
  cv::LineIterator it(blocked, p, q, 8);
  for (int i = 0; i < it.count; ++i, ++it) {
    const cv::Point c = it.pos();
    if (c == q) return true;
    if (blocked.at<uint8_t>(c) && !ignore.at<uint8_t>(c)) return false;
  }
  return true;
}

}  // namespace

NavGrid NavGrid::Build(const scenes::Layout& layout, const scenes::HouseMesh& mesh, const NavConfig& config) {
  NavGrid n;
  n.config_ = config;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  bool any_floor = false;
  for (const scenes::MeshPart& p : mesh.parts) {
    if (p.kind == scenes::MeshKind::kFloor && !p.indices.empty()) any_floor = true;
    for (const auto& v : p.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  if (!any_floor) throw Error(layout.name + ": the scene has no floor (no mesh part of kind floor)");
  const double margin = 0.5;
  n.spec_.cell = config.cell;
  n.spec_.origin = scenes::Vec2(lo.x() - margin, lo.y() - margin);
  const cv::Size size =
      api::GridCells(hi.x() - lo.x() + 2 * margin, hi.y() - lo.y() + 2 * margin, config.cell, layout.name + ": the navigation grid");
  n.spec_.cols = size.width;
  n.spec_.rows = size.height;
  const scenes::GridSpec& g = n.spec_;
  n.floor_ = cv::Mat::zeros(g.rows, g.cols, CV_8U);
  n.obstacle_ = cv::Mat::zeros(g.rows, g.cols, CV_8U);
  n.tall_ = cv::Mat::zeros(g.rows, g.cols, CV_8U);
  std::map<int, cv::Mat> object_cells;
  for (const scenes::MeshPart& p : mesh.parts) {
    if (p.kind == scenes::MeshKind::kCeiling) continue;
    for (size_t i = 0; i + 2 < p.indices.size(); i += 3) {
      const auto& a = p.vertices[p.indices[i]];
      const auto& b = p.vertices[p.indices[i + 1]];
      const auto& c = p.vertices[p.indices[i + 2]];
      if (p.kind == scenes::MeshKind::kFloor) {
        DrawTriangle(n.floor_, g, a, b, c);
        continue;
      }
      const float zmin = std::min({a.z(), b.z(), c.z()});
      const float zmax = std::max({a.z(), b.z(), c.z()});
      if (zmin <= config.robot_height && zmax >= 0.02f) DrawTriangle(n.obstacle_, g, a, b, c);
      // What blocks the camera's view: anything spanning the camera height.
      if (zmin <= config.camera_height && zmax >= config.camera_height) DrawTriangle(n.tall_, g, a, b, c);
      if (p.kind == scenes::MeshKind::kObject) {
        cv::Mat& cells = object_cells[p.instance_id];
        if (cells.empty()) cells = cv::Mat::zeros(g.rows, g.cols, CV_8U);
        DrawTriangle(cells, g, a, b, c);
      }
    }
  }
  // Navigable: floor, and the robot's disc clear of obstacles and of non-floor.
  cv::Mat free = n.floor_ & ~n.obstacle_;
  cv::Mat padded, dist;
  cv::copyMakeBorder(free, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  n.navigable_ = dist(cv::Rect(1, 1, g.cols, g.rows)) > (config.robot_radius / g.cell + 0.5);

  // Room types from the layout's polygons.
  n.room_type_ = cv::Mat(g.rows, g.cols, CV_32S, cv::Scalar(-1));
  for (const scenes::Room& r : layout.rooms) {
    std::vector<cv::Point> poly;
    for (const scenes::Vec2& p : r.polygon) poly.push_back(Sub(g, p.x(), p.y()));
    cv::fillPoly(n.room_type_, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(static_cast<int>(r.type)),
                 cv::LINE_8, kShift);
  }

  // View points.
  const int reach = static_cast<int>(std::ceil(config.view_point_radius / g.cell));
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * reach + 1, 2 * reach + 1));
  for (const scenes::ObjectInstance& o : layout.objects) {
    n.category_of_[o.id] = o.category;
    auto it = object_cells.find(o.id);
    std::vector<cv::Point>& vps = n.view_points_[o.id];
    if (it == object_cells.end()) continue;
    const cv::Mat& cells = it->second;
    cv::Mat near;
    cv::dilate(cells, near, kernel);
    near &= n.navigable_;
    std::vector<cv::Point> candidates, targets;
    cv::findNonZero(near, candidates);
    cv::findNonZero(cells, targets);
    if (targets.empty()) continue;
    for (const cv::Point& c : candidates) {
      // The nearest cell of the object, and a clear line of sight to it.
      cv::Point best = targets[0];
      int best_d = INT32_MAX;
      for (const cv::Point& t : targets) {
        const int d = (t.x - c.x) * (t.x - c.x) + (t.y - c.y) * (t.y - c.y);
        if (d < best_d) {
          best_d = d;
          best = t;
        }
      }
      if (LineClear(n.tall_, cells, c, best)) vps.push_back(c);
    }
  }
  n.fields_ = std::make_shared<std::map<api::ObjectCategory, cv::Mat>>();
  n.fields_mutex_ = std::make_shared<std::mutex>();
  return n;
}

bool NavGrid::Navigable(double x, double y) const {
  const cv::Point c = spec_.ToCell({x, y});
  return spec_.InBounds(c) && navigable_.at<uint8_t>(c);
}

const std::vector<cv::Point>& NavGrid::ViewPoints(int instance_id) const {
  static const std::vector<cv::Point> kNone;
  auto it = view_points_.find(instance_id);
  return it == view_points_.end() ? kNone : it->second;
}

std::vector<int> NavGrid::Instances(api::ObjectCategory category) const {
  std::vector<int> out;
  for (const auto& [id, c] : category_of_) {
    if (c == category) out.push_back(id);
  }
  return out;
}

const cv::Mat& NavGrid::GeodesicField(api::ObjectCategory category) const {
  std::lock_guard<std::mutex> lock(*fields_mutex_);
  auto it = fields_->find(category);
  if (it != fields_->end()) return it->second;
  std::vector<cv::Point> sources;
  for (int id : Instances(category)) {
    const auto& v = ViewPoints(id);
    sources.insert(sources.end(), v.begin(), v.end());
  }
  return (*fields_)[category] = api::AnyAngleDistances(navigable_, sources, spec_.cell);
}

double NavGrid::GeodesicToCategory(double x, double y, api::ObjectCategory category) const {
  const cv::Point c = spec_.ToCell({x, y});
  if (!spec_.InBounds(c)) return std::numeric_limits<double>::infinity();
  const cv::Mat& field = GeodesicField(category);
  if (navigable_.at<uint8_t>(c)) return field.at<float>(c);
  // Off the navigable cells (pressed against an obstacle within the contact
  // slop): snap to the nearest navigable cell within kSnap, as Habitat snaps to
  // its navmesh, adding the snap distance.
  constexpr double kSnap = 0.3;
  const int reach = static_cast<int>(std::ceil(kSnap / spec_.cell));
  double best = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const cv::Point q(c.x + dx, c.y + dy);
      if (!spec_.InBounds(q) || !navigable_.at<uint8_t>(q)) continue;
      const double snap = (spec_.Center(q.x, q.y) - scenes::Vec2(x, y)).norm();
      if (snap <= kSnap) best = std::min(best, snap + field.at<float>(q));
    }
  }
  return best;
}

}  // namespace zsn::sim
