#include "scenes/grid/floor_grid.h"

#include <cmath>
#include <limits>
#include <queue>

#include <opencv2/imgproc.hpp>

#include "core/grid_search.h"

namespace zsn::scenes {
namespace {

constexpr int kShift = 4;  // subpixel bits for OpenCV drawing
constexpr double kScale = 1 << kShift;

cv::Point Sub(const GridSpec& spec, const Vec2& p) {
  return cv::Point(static_cast<int>(std::lround((p.x() - spec.origin.x()) / spec.cell * kScale - 0.5 * kScale)),
                   static_cast<int>(std::lround((p.y() - spec.origin.y()) / spec.cell * kScale - 0.5 * kScale)));
}

std::vector<cv::Point> SubPoly(const GridSpec& spec, const Polygon& poly) {
  std::vector<cv::Point> out;
  out.reserve(poly.size());
  for (const Vec2& p : poly) out.push_back(Sub(spec, p));
  return out;
}

// The rectangle of an opening through its wall: width along, `depth` across.
Polygon OpeningBox(const Opening& o, double depth) {
  const Vec2 d = (o.b - o.a).normalized();
  const Vec2 n(-d.y(), d.x());
  const double h = 0.5 * depth;
  return {o.a - h * n, o.b - h * n, o.b + h * n, o.a + h * n};
}

double WallThicknessAt(const Layout& layout, const Opening& o) {
  if (o.wall >= 0 && o.wall < static_cast<int>(layout.walls.size())) {
    return layout.walls[o.wall].thickness;
  }
  double t = 0.0;
  for (const Wall& w : layout.walls) t = std::max(t, w.thickness);
  return t > 0.0 ? t : 0.1;
}

}  // namespace

FloorGrid FloorGrid::Rasterize(const Layout& layout, const RasterOptions& options) {
  FloorGrid g;
  auto [lo, hi] = Bounds(layout);
  g.spec_.cell = options.cell;
  g.spec_.origin = lo - Vec2(options.margin, options.margin);
  const cv::Size size = api::GridCells(hi.x() - lo.x() + 2 * options.margin, hi.y() - lo.y() + 2 * options.margin,
                                       options.cell, layout.name + ": the floor grid");
  g.spec_.cols = size.width;
  g.spec_.rows = size.height;
  const GridSpec& s = g.spec_;

  g.room_ = cv::Mat(s.rows, s.cols, CV_32S, cv::Scalar(-1));
  for (size_t i = 0; i < layout.rooms.size(); ++i) {
    std::vector<std::vector<cv::Point>> polys = {SubPoly(s, layout.rooms[i].polygon)};
    cv::fillPoly(g.room_, polys, cv::Scalar(static_cast<int>(i)), cv::LINE_8, kShift);
  }
  cv::Mat floor = g.room_ >= 0;

  g.wall_ = cv::Mat::zeros(s.rows, s.cols, CV_8U);
  for (const Wall& w : layout.walls) {
    const Vec2 d = (w.b - w.a).norm() > 0 ? Vec2((w.b - w.a).normalized()) : Vec2(1, 0);
    const Vec2 n(-d.y(), d.x());
    const double h = 0.5 * w.thickness;
    // Extend by half the thickness so corners close.
    const Vec2 a = w.a - h * d;
    const Vec2 b = w.b + h * d;
    std::vector<cv::Point> box = SubPoly(s, {a - h * n, b - h * n, b + h * n, a + h * n});
    cv::fillConvexPoly(g.wall_, box, cv::Scalar(255), cv::LINE_8, kShift);
  }
  cv::Mat door = cv::Mat::zeros(s.rows, s.cols, CV_8U);
  for (const Opening& o : layout.doors) {
    // Cut through the wall and one cell either side.
    const double depth = WallThicknessAt(layout, o) + 2.5 * s.cell;
    cv::fillConvexPoly(door, SubPoly(s, OpeningBox(o, depth)), cv::Scalar(255), cv::LINE_8, kShift);
  }
  g.wall_.setTo(0, door);
  g.free_ = (floor | door) & ~g.wall_;
  // Outside the house an exterior door's cells count as floor only within the wall.
  for (const Opening& o : layout.doors) {
    if (!o.exterior) continue;
    cv::Mat outside = cv::Mat::zeros(s.rows, s.cols, CV_8U);
    const double depth = WallThicknessAt(layout, o) + 2.5 * s.cell;
    cv::fillConvexPoly(outside, SubPoly(s, OpeningBox(o, depth)), cv::Scalar(255), cv::LINE_8, kShift);
    cv::Mat within_wall = cv::Mat::zeros(s.rows, s.cols, CV_8U);
    cv::fillConvexPoly(within_wall, SubPoly(s, OpeningBox(o, WallThicknessAt(layout, o))),
                       cv::Scalar(255), cv::LINE_8, kShift);
    cv::Mat drop = outside & (g.room_ < 0) & ~within_wall;
    g.free_.setTo(0, drop);
  }

  if (options.furniture) {
    for (const ObjectInstance& o : layout.objects) {
      if (o.placement == Placement::kOnWall || o.position.z() > 0.3) continue;
      cv::fillConvexPoly(g.free_, SubPoly(s, Footprint(o)), cv::Scalar(0), cv::LINE_8, kShift);
    }
  }
  return g;
}

cv::Mat FloorGrid::Navigable(double radius) const {
  cv::Mat padded;
  cv::copyMakeBorder(free_, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat dist;
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  dist = dist(cv::Rect(1, 1, free_.cols, free_.rows));
  // A cell's centre is half a cell from the blocked cell's edge per cell of distance.
  const double cells = radius / spec_.cell + 0.5;
  cv::Mat nav = dist > cells;
  return nav;
}

Reachability CheckReachability(const Layout& layout, const FloorGrid& grid, double radius) {
  Reachability out;
  const cv::Mat nav = grid.Navigable(radius);
  cv::Mat labels;
  const int n = cv::connectedComponents(nav, labels, 8, CV_32S);
  std::vector<int> sizes(n, 0);
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l > 0) ++sizes[l];
    }
  }
  int main = 0;
  for (int l = 1; l < n; ++l) {
    out.navigable_cells += sizes[l];
    if (sizes[l] > sizes[main] || main == 0) main = l;
  }
  out.main_component_cells = main > 0 ? sizes[main] : 0;
  std::vector<bool> reached(layout.rooms.size(), false);
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x) {
      if (main > 0 && labels.at<int>(y, x) == main) {
        const int r = grid.room().at<int>(y, x);
        if (r >= 0) reached[r] = true;
      }
    }
  }
  for (size_t i = 0; i < layout.rooms.size(); ++i) {
    if (!reached[i]) out.unreachable_rooms.push_back(layout.rooms[i].id);
  }
  return out;
}

std::vector<int> RoomsUnreachableThroughDoors(const Layout& layout) {
  const size_t n = layout.rooms.size();
  std::vector<std::vector<int>> adjacent(n);
  for (const Opening& d : layout.doors) {
    for (int a : d.rooms) {
      for (int b : d.rooms) {
        const int ia = RoomIndex(layout, a);
        const int ib = RoomIndex(layout, b);
        if (ia >= 0 && ib >= 0 && ia != ib) adjacent[ia].push_back(ib);
      }
    }
  }
  int start = -1;  // the largest room unless there is a front door
  for (size_t i = 0; i < n; ++i) {
    if (start < 0 || Area(layout.rooms[i].polygon) > Area(layout.rooms[start].polygon)) start = static_cast<int>(i);
  }
  if (layout.exterior_door >= 0 && !layout.doors[layout.exterior_door].rooms.empty()) {
    const int i = RoomIndex(layout, layout.doors[layout.exterior_door].rooms.front());
    if (i >= 0) start = i;
  }
  std::vector<bool> seen(n, false);
  std::vector<int> stack;
  if (start >= 0) {
    stack.push_back(start);
    seen[start] = true;
  }
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (int j : adjacent[i]) {
      if (!seen[j]) {
        seen[j] = true;
        stack.push_back(j);
      }
    }
  }
  std::vector<int> out;
  for (size_t i = 0; i < n; ++i) {
    if (!seen[i]) out.push_back(layout.rooms[i].id);
  }
  return out;
}

}  // namespace zsn::scenes
