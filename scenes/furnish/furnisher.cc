#include "scenes/furnish/furnisher.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "scenes/grid/floor_grid.h"
#include "core/rng.h"

namespace zsn::scenes {
namespace {

constexpr int kShift = 4;

std::vector<cv::Point> Cells(const GridSpec& g, const Polygon& poly) {
  std::vector<cv::Point> out;
  for (const Vec2& p : poly) {
    out.emplace_back(static_cast<int>(std::lround(((p.x() - g.origin.x()) / g.cell - 0.5) * (1 << kShift))),
                     static_cast<int>(std::lround(((p.y() - g.origin.y()) / g.cell - 0.5) * (1 << kShift))));
  }
  return out;
}

Polygon Grow(const Polygon& rect_footprint, const ObjectInstance& o, double margin) {
  ObjectInstance big = o;
  big.size.x() += 2 * margin;
  big.size.y() += 2 * margin;
  (void)rect_footprint;
  return Footprint(big);
}

class Placer {
 public:
  Placer(Layout& layout, const FurnishConfig& config) : layout_(layout), config_(config) {
    RasterOptions ro;
    ro.furniture = false;
    grid_ = FloorGrid::Rasterize(layout, ro);
    const GridSpec& g = grid_.spec();
    blocked_ = ~grid_.free();  // walls and everything outside the rooms
    doors_ = cv::Mat::zeros(g.rows, g.cols, CV_8U);
    for (const Opening& d : layout.doors) {
      const Vec2 dir = (d.b - d.a).normalized();
      const Vec2 n(-dir.y(), dir.x());
      const double h = 0.5 * d.width() + 0.1;
      const Vec2 m = 0.5 * (d.a + d.b);
      const double c = config.door_clearance;
      const Polygon zone = {m - h * dir - c * n, m + h * dir - c * n, m + h * dir + c * n, m - h * dir + c * n};
      cv::fillConvexPoly(doors_, Cells(g, zone), cv::Scalar(255), cv::LINE_8, kShift);
    }
    wall_items_ = cv::Mat::zeros(g.rows, g.cols, CV_8U);
    furniture_ = cv::Mat::zeros(g.rows, g.cols, CV_8U);
    for (const ObjectInstance& o : layout.objects) Mark(o);
    baseline_ = Reachable(grid_.free() & ~furniture_);
  }

  // Tries the piece's own placement, then, for a corner piece, anywhere along a
  // wall; a chair first tries the sides of a table already in the room.
  bool TryPlace(ObjectInstance& o, const Room& room, Rng& rng) {
    if (o.category == api::ObjectCategory::kChair && o.asset == "Chair") {
      for (const ObjectInstance& t : layout_.objects) {
        if (t.room != room.id || (t.asset != "DiningTable" && t.asset != "Desk")) continue;
        for (int side = 0; side < 4; ++side) {
          if (TryAt(o, room, ChairBeside(o, t, (side + rng.Int(0, 3)) % 4))) return true;
        }
      }
    }
    if (TryKind(o, room, rng)) return true;
    if (o.placement == Placement::kCorner) {
      o.placement = Placement::kWall;
      if (TryKind(o, room, rng)) return true;
      o.placement = Placement::kCorner;
    }
    return false;
  }

  bool TryKind(ObjectInstance& o, const Room& room, Rng& rng) {
    for (int attempt = 0; attempt < config_.tries; ++attempt) {
      if (!Propose(o, room, rng)) continue;
      if (o.placement == Placement::kOnTop) return true;  // stands on its base
      if (TryAt(o, room, o)) return true;
    }
    return false;
  }

  // Accepts `candidate` (a pose for o) if it is valid, copying it into o.
  bool TryAt(ObjectInstance& o, const Room& room, const ObjectInstance& candidate) {
    const GridSpec& g = grid_.spec();
    {
      o.position = candidate.position;
      o.yaw = candidate.yaw;

      // Inside the room.
      const Polygon fp = Footprint(o);
      bool inside = true;
      for (const Vec2& p : fp) inside &= Contains(room.polygon, p);
      if (!inside) return false;
      cv::Mat mask = cv::Mat::zeros(g.rows, g.cols, CV_8U);
      cv::fillConvexPoly(mask, Cells(g, fp), cv::Scalar(255), cv::LINE_8, kShift);
      if (o.placement == Placement::kOnWall) {
        if (cv::countNonZero(mask & (doors_ | wall_items_))) return false;
        wall_items_ |= mask;
        return true;
      }
      // Walls are checked with the footprint 3 cm smaller: the room polygon test
      // above is exact, and a piece 2 cm from a wall would touch its raster.
      cv::Mat core = cv::Mat::zeros(g.rows, g.cols, CV_8U);
      cv::fillConvexPoly(core, Cells(g, Grow({}, o, -0.03)), cv::Scalar(255), cv::LINE_8, kShift);
      if (cv::countNonZero(core & blocked_) || cv::countNonZero(mask & (doors_ | furniture_))) return false;
      const cv::Mat trial = furniture_ | mask;
      const Reach r = Reachable(grid_.free() & ~trial);
      if (r.unreachable_rooms > baseline_.unreachable_rooms || r.components > baseline_.components) return false;
      furniture_ = trial;
      return true;
    }
  }

  // A chair at the middle of one side of a table, facing it.
  static ObjectInstance ChairBeside(const ObjectInstance& chair, const ObjectInstance& table, int side) {
    ObjectInstance c = chair;
    const Vec2 ux(std::cos(table.yaw), std::sin(table.yaw));
    const Vec2 uy(-ux.y(), ux.x());
    const Vec2 centre = table.position.head<2>();
    Vec2 out;
    double reach;
    if (side % 2 == 0) {
      out = side == 0 ? uy : Vec2(-uy);
      reach = 0.5 * table.size.y();
    } else {
      out = side == 1 ? ux : Vec2(-ux);
      reach = 0.5 * table.size.x();
    }
    const Vec2 p = centre + out * (reach + 0.5 * chair.size.y() - 0.05);
    c.position = Vec3(p.x(), p.y(), 0.0);
    // The chair's front (local +y) faces the table.
    c.yaw = std::atan2(-out.y(), -out.x()) - 0.5 * M_PI;
    return c;
  }

 private:
  struct Reach {
    int unreachable_rooms = 0;
    int components = 0;
  };

  void Mark(const ObjectInstance& o) {
    const GridSpec& g = grid_.spec();
    if (o.placement == Placement::kOnWall || o.position.z() > 0.3) return;
    cv::fillConvexPoly(furniture_, Cells(g, Footprint(o)), cv::Scalar(255), cv::LINE_8, kShift);
  }

  Reach Reachable(const cv::Mat& free) const {
    cv::Mat padded, dist;
    cv::copyMakeBorder(free, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const cv::Mat nav = dist(cv::Rect(1, 1, free.cols, free.rows)) > (config_.robot_radius / grid_.spec().cell + 0.5);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(nav, labels, stats, centroids, 8, CV_32S);
    Reach r;
    int main = 0;
    for (int l = 1; l < n; ++l) {
      if (stats.at<int>(l, cv::CC_STAT_AREA) >= 20) ++r.components;  // ignore specks under 5 cm²x20
      if (main == 0 || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(main, cv::CC_STAT_AREA)) main = l;
    }
    std::vector<bool> reached(layout_.rooms.size(), false);
    for (int y = 0; y < labels.rows; ++y) {
      const int* lab = labels.ptr<int>(y);
      const int* room = grid_.room().ptr<int>(y);
      for (int x = 0; x < labels.cols; ++x) {
        if (main && lab[x] == main && room[x] >= 0) reached[room[x]] = true;
      }
    }
    r.unreachable_rooms = static_cast<int>(std::count(reached.begin(), reached.end(), false));
    return r;
  }

  bool Propose(ObjectInstance& o, const Room& room, Rng& rng) {
    const Polygon& poly = room.polygon;
    const size_t n = poly.size();
    if (o.placement == Placement::kOnTop) {
      // On a piece of `asset` in the same room (the caller set o.asset's base in `on_`).
      std::vector<const ObjectInstance*> bases;
      for (const ObjectInstance& b : layout_.objects) {
        if (b.room == room.id && b.asset == on_) bases.push_back(&b);
      }
      if (bases.empty()) return false;
      const ObjectInstance& b = *bases[rng.Int(0, static_cast<int>(bases.size()) - 1)];
      o.yaw = b.yaw;
      o.position = Vec3(b.position.x(), b.position.y(), b.position.z() + b.size.z());
      return true;
    }
    if (o.placement == Placement::kMiddle) {
      Vec2 lo = poly[0], hi = poly[0];
      for (const Vec2& p : poly) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const Vec2 c(rng.Uniform(lo.x(), hi.x()), rng.Uniform(lo.y(), hi.y()));
      o.yaw = 0.5 * M_PI * rng.Int(0, 3);
      o.position = Vec3(c.x(), c.y(), 0.0);
      // Keep clear of the walls: the grown footprint must stay inside.
      for (const Vec2& p : Grow({}, o, 0.45)) {
        if (!Contains(poly, p)) return false;
      }
      return true;
    }
    // Against a wall: an edge long enough, along it at random (or at an end for a corner).
    const size_t k = static_cast<size_t>(rng.Int(0, static_cast<int>(n) - 1));
    const Vec2 a = poly[k], b = poly[(k + 1) % n];
    const double len = (b - a).norm();
    const double w = o.size.x();
    if (len < w + 2 * config_.wall_gap + 0.05) return false;
    const Vec2 d = (b - a) / len;
    const Vec2 inward(-d.y(), d.x());  // counter-clockwise polygon
    double t;
    if (o.placement == Placement::kCorner) {
      t = rng.Bernoulli(0.5) ? 0.5 * w + config_.wall_gap : len - 0.5 * w - config_.wall_gap;
    } else {
      t = rng.Uniform(0.5 * w + config_.wall_gap, len - 0.5 * w - config_.wall_gap);
    }
    const Vec2 c = a + t * d + inward * (0.5 * o.size.y() + config_.wall_gap);
    o.yaw = std::atan2(d.y(), d.x());
    const double z = o.placement == Placement::kOnWall ? rng.Uniform(1.1, 1.5) - 0.5 * o.size.z() : 0.0;
    o.position = Vec3(c.x(), c.y(), std::max(0.0, z));
    return true;
  }

 public:
  std::string on_;

 private:
  Layout& layout_;
  FurnishConfig config_;
  FloorGrid grid_;
  cv::Mat blocked_, doors_, furniture_, wall_items_;
  Reach baseline_;
};

ObjectInstance FromPrior(const FurniturePrior& p, int room) {
  ObjectInstance o;
  o.category = p.category;
  o.asset = p.asset;
  o.room = room;
  o.size = p.size;
  o.placement = p.placement;
  o.mesh = "box";
  return o;
}

}  // namespace

FurnishStats Furnish(Layout& layout, uint64_t seed, const FurniturePriors& priors, const FurnishConfig& config) {
  Rng rng(seed);
  Placer placer(layout, config);
  FurnishStats stats;
  int next_id = 1;
  for (const ObjectInstance& o : layout.objects) next_id = std::max(next_id, o.id + 1);
  for (const Room& room : layout.rooms) {
    auto it = priors.rooms.find(room.type);
    if (it == priors.rooms.end()) continue;
    // Big floor pieces first, wall and top pieces last.
    std::vector<FurniturePrior> list = it->second;
    std::stable_sort(list.begin(), list.end(), [](const FurniturePrior& a, const FurniturePrior& b) {
      auto rank = [](const FurniturePrior& p) {
        return p.placement == Placement::kOnTop ? 2 : p.placement == Placement::kOnWall ? 1 : 0;
      };
      if (rank(a) != rank(b)) return rank(a) < rank(b);
      return a.size.x() * a.size.y() > b.size.x() * b.size.y();
    });
    for (const FurniturePrior& p : list) {
      // A fixture already there (R2V) stands for its category.
      const bool have = std::any_of(layout.objects.begin(), layout.objects.end(), [&](const ObjectInstance& o) {
        return o.room == room.id && o.category == p.category && o.asset != p.asset && o.mesh == "box" &&
               layout.source == "r2v";
      });
      if (have || !rng.Bernoulli(std::min(1.0, p.probability * config.density))) continue;
      const int count = p.max_count > 1 ? rng.Int(1, p.max_count) : 1;
      for (int i = 0; i < count; ++i) {
        ObjectInstance o = FromPrior(p, room.id);
        placer.on_ = p.on;
        // A piece that stands on another brings its base when the room has none.
        if (o.placement == Placement::kOnTop &&
            std::none_of(layout.objects.begin(), layout.objects.end(),
                         [&](const ObjectInstance& b) { return b.room == room.id && b.asset == p.on; })) {
          auto base = std::find_if(list.begin(), list.end(), [&](const FurniturePrior& q) { return q.asset == p.on; });
          if (base == list.end()) continue;
          ObjectInstance b = FromPrior(*base, room.id);
          if (!placer.TryPlace(b, room, rng)) {
            ++stats.failed;
            ++stats.failed_by_asset[o.asset];
            continue;
          }
          b.id = next_id++;
          layout.objects.push_back(b);
          ++stats.placed;
        }
        if (placer.TryPlace(o, room, rng)) {
          o.id = next_id++;
          layout.objects.push_back(o);
          ++stats.placed;
        } else {
          ++stats.failed;
          ++stats.failed_by_asset[o.asset];
        }
      }
    }
  }
  return stats;
}

}  // namespace zsn::scenes
