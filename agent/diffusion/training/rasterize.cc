#include "agent/diffusion/training/rasterize.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace zsn::agent::diffusion {
namespace {

constexpr int kShift = 4;  // subpixel bits for OpenCV drawing
constexpr double kScale = 1 << kShift;

// Plan point -> subpixel image point of a raster whose cell (0, 0) has its
// corner at `origin` (x east = column, y north = decreasing row).
struct Frame {
  scenes::Vec2 origin;  // plan point of the top-left corner
  double cell = 0.25;
  cv::Point Sub(const scenes::Vec2& p) const {
    return cv::Point(static_cast<int>(std::lround(((p.x() - origin.x()) / cell - 0.5) * kScale)),
                     static_cast<int>(std::lround(((origin.y() - p.y()) / cell - 0.5) * kScale)));
  }
  std::vector<cv::Point> Sub(const scenes::Polygon& poly) const {
    std::vector<cv::Point> out;
    out.reserve(poly.size());
    for (const scenes::Vec2& p : poly) out.push_back(Sub(p));
    return out;
  }
};

scenes::Polygon WallBox(const scenes::Wall& w) {
  const scenes::Vec2 d = (w.b - w.a).norm() > 0 ? scenes::Vec2((w.b - w.a).normalized()) : scenes::Vec2(1, 0);
  const scenes::Vec2 n(-d.y(), d.x());
  const double h = 0.5 * w.thickness;
  const scenes::Vec2 a = w.a - h * d, b = w.b + h * d;
  return {a - h * n, b - h * n, b + h * n, a + h * n};
}

}  // namespace

PlanGrid Rasterize(const scenes::Layout& layout, const RasterizeOptions& o) {
  if (o.size <= 0 || o.cell <= 0 || o.supersample <= 0) throw Error("Rasterize: size, cell and supersample must be > 0");
  scenes::Vec2 center = o.center;
  if (!center.allFinite()) {
    const auto [lo, hi] = scenes::Bounds(layout);
    center = 0.5 * (lo + hi);
  }
  const double half = 0.5 * o.size * o.cell;
  const scenes::Vec2 origin(center.x() - half, center.y() + half);

  // Rooms (type + 1, 0 = outside) and walls at the fine resolution.
  const int k = o.supersample;
  const int fine_n = o.size * k;
  const Frame fine{origin, o.cell / k};
  cv::Mat room(fine_n, fine_n, CV_8U, cv::Scalar(0));
  for (const scenes::Room& r : layout.rooms) {
    if (r.polygon.size() < 3) continue;
    std::vector<std::vector<cv::Point>> polys = {fine.Sub(r.polygon)};
    cv::fillPoly(room, polys, cv::Scalar(static_cast<int>(r.type) + 1), cv::LINE_8, kShift);
  }
  cv::Mat fine_wall(fine_n, fine_n, CV_8U, cv::Scalar(0));
  for (const scenes::Wall& w : layout.walls) {
    cv::fillConvexPoly(fine_wall, fine.Sub(WallBox(w)), cv::Scalar(1), cv::LINE_8, kShift);
  }

  // Coarse walls: centre lines, one cell wide.
  const Frame coarse{origin, o.cell};
  cv::Mat wall(o.size, o.size, CV_8U, cv::Scalar(0));
  for (const scenes::Wall& w : layout.walls) {
    cv::line(wall, coarse.Sub(w.a), coarse.Sub(w.b), cv::Scalar(1), 1, cv::LINE_8, kShift);
  }
  cv::Mat door(o.size, o.size, CV_8U, cv::Scalar(0));
  for (const scenes::Opening& d : layout.doors) {
    // Shortened by a third of a cell at each end so the door does not eat the wall beside it.
    const double len = d.width();
    if (len <= 0) continue;
    const scenes::Vec2 u = (d.b - d.a) / len;
    const double cut = std::min(o.cell / 3.0, 0.45 * len);
    cv::line(door, coarse.Sub(d.a + cut * u), coarse.Sub(d.b - cut * u), cv::Scalar(1), 1, cv::LINE_8, kShift);
  }

  PlanGrid g(o.size, kOutside, o.cell);
  g.name = layout.name;
  std::array<int, kNumRooms + 1> votes{};
  for (int r = 0; r < o.size; ++r) {
    for (int c = 0; c < o.size; ++c) {
      votes.fill(0);
      int walls = 0;
      for (int y = r * k; y < (r + 1) * k; ++y) {
        const uint8_t* rp = room.ptr<uint8_t>(y);
        const uint8_t* wp = fine_wall.ptr<uint8_t>(y);
        for (int x = c * k; x < (c + 1) * k; ++x) {
          if (wp[x]) {
            ++walls;
          } else {
            ++votes[rp[x]];
          }
        }
      }
      uint8_t cls;
      if (door.at<uint8_t>(r, c)) {
        cls = kDoor;
      } else if (wall.at<uint8_t>(r, c) || walls * 10 >= 6 * k * k) {
        cls = kWall;
      } else {
        const int best = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
        cls = best == 0 ? kOutside : static_cast<uint8_t>(best - 1);
      }
      g.at(r, c) = cls;
    }
  }
  return g;
}

}  // namespace zsn::agent::diffusion
