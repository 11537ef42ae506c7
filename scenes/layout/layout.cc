#include "scenes/layout/layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace zsn::scenes {

std::string_view PlacementName(Placement p) {
  switch (p) {
    case Placement::kWall: return "wall";
    case Placement::kCorner: return "corner";
    case Placement::kMiddle: return "middle";
    case Placement::kOnWall: return "on_wall";
    case Placement::kOnTop: return "on_top";
  }
  return "middle";
}

std::optional<Placement> PlacementFromName(std::string_view name) {
  for (Placement p : {Placement::kWall, Placement::kCorner, Placement::kMiddle, Placement::kOnWall, Placement::kOnTop}) {
    if (name == PlacementName(p)) return p;
  }
  return std::nullopt;
}

double SignedArea(const Polygon& polygon) {
  double sum = 0.0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    sum += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * sum;
}

double Area(const Polygon& polygon) { return std::abs(SignedArea(polygon)); }

bool Contains(const Polygon& polygon, const Vec2& point) {
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x = (b.x() - a.x()) * (point.y() - a.y()) / (b.y() - a.y()) + a.x();
      if (point.x() < x) inside = !inside;
    }
  }
  return inside;
}

Vec2 Centroid(const Polygon& polygon) {
  const double a = SignedArea(polygon);
  if (std::abs(a) < 1e-12) {
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : polygon) mean += p;
    return polygon.empty() ? mean : Vec2(mean / static_cast<double>(polygon.size()));
  }
  Vec2 c = Vec2::Zero();
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    const double cross = p.x() * q.y() - q.x() * p.y();
    c += (p + q) * cross;
  }
  return c / (6.0 * a);
}

Polygon Footprint(const ObjectInstance& object) {
  const double c = std::cos(object.yaw);
  const double s = std::sin(object.yaw);
  const Vec2 ux(c, s);
  const Vec2 uy(-s, c);
  const Vec2 center = object.position.head<2>();
  const double hx = 0.5 * object.size.x();
  const double hy = 0.5 * object.size.y();
  return {center - hx * ux - hy * uy, center + hx * ux - hy * uy, center + hx * ux + hy * uy,
          center - hx * ux + hy * uy};
}

std::pair<Vec2, Vec2> Bounds(const Layout& layout) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec2 lo(kInf, kInf);
  Vec2 hi(-kInf, -kInf);
  auto add = [&](const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const Room& r : layout.rooms) {
    for (const Vec2& p : r.polygon) add(p);
  }
  for (const Wall& w : layout.walls) {
    add(w.a);
    add(w.b);
  }
  if (lo.x() > hi.x()) return {Vec2::Zero(), Vec2::Zero()};
  return {lo, hi};
}

double FloorArea(const Layout& layout) {
  double area = 0.0;
  for (const Room& r : layout.rooms) area += Area(r.polygon);
  return area;
}

void RemoveRooms(Layout& layout, const std::vector<int>& room_ids) {
  if (room_ids.empty()) return;
  std::map<int, int> renumber;
  std::vector<Room> rooms;
  for (Room& r : layout.rooms) {
    if (std::find(room_ids.begin(), room_ids.end(), r.id) != room_ids.end()) continue;
    renumber[r.id] = static_cast<int>(rooms.size());
    r.id = static_cast<int>(rooms.size());
    rooms.push_back(std::move(r));
  }
  layout.rooms = std::move(rooms);
  auto remap = [&](std::vector<Opening>& openings, int* tracked) {
    std::vector<Opening> kept;
    int new_tracked = -1;
    for (size_t i = 0; i < openings.size(); ++i) {
      Opening o = openings[i];
      std::vector<int> rs;
      for (int r : o.rooms) {
        auto it = renumber.find(r);
        if (it != renumber.end()) rs.push_back(it->second);
      }
      // An inner opening that lost a side leads nowhere now.
      if (rs.empty() || (!o.exterior && rs.size() < o.rooms.size())) continue;
      o.rooms = rs;
      o.id = static_cast<int>(kept.size());
      if (tracked && static_cast<int>(i) == *tracked) new_tracked = o.id;
      kept.push_back(o);
    }
    openings = std::move(kept);
    if (tracked) *tracked = new_tracked;
  };
  remap(layout.doors, &layout.exterior_door);
  remap(layout.windows, nullptr);
  std::vector<ObjectInstance> objects;
  for (ObjectInstance& o : layout.objects) {
    auto it = renumber.find(o.room);
    if (it == renumber.end()) continue;
    o.room = it->second;
    objects.push_back(std::move(o));
  }
  layout.objects = std::move(objects);
}

int RoomIndex(const Layout& layout, int room_id) {
  for (size_t i = 0; i < layout.rooms.size(); ++i) {
    if (layout.rooms[i].id == room_id) return static_cast<int>(i);
  }
  return -1;
}

bool FitDoor(Opening& door, double min_width, const std::function<bool(const Vec2&)>& fits) {
  const double width = door.width();
  if (width < 1e-6) return false;
  const Vec2 d = (door.b - door.a) / width;
  const Vec2 m = 0.5 * (door.a + door.b);
  const double half = 0.5 * width, span = half + min_width, step = 0.01;
  const int n = static_cast<int>(std::floor(2 * span / step)) + 1;
  auto at = [&](int i) { return -span + i * step; };
  // A door whose both ends fit and that is wide enough stays as it is.
  if (width >= min_width - 1e-6 && fits(door.a) && fits(door.b) && fits(m)) return false;
  double lo = 0.0, hi = 0.0, most = 0.0;
  for (int i = 0; i < n;) {
    if (!fits(m + at(i) * d)) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < n && fits(m + at(j + 1) * d)) ++j;
    const double overlap = std::min(at(j), half) - std::max(at(i), -half);
    if (overlap > most) most = overlap, lo = at(i), hi = at(j);
    i = j + 1;
  }
  if (most <= 0.0) return false;
  // The stretch's ends to a millimetre, between the last sample that fits and
  // the first that does not.
  auto refine = [&](double in, double out) {
    for (int k = 0; k < 4; ++k) {
      const double mid = 0.5 * (in + out);
      (fits(m + mid * d) ? in : out) = mid;
    }
    return in;
  };
  if (lo > -span) lo = refine(lo, lo - step);
  if (hi < span) hi = refine(hi, hi + step);
  // A stretch that cannot hold the door as it is: leave it (never narrower).
  if (hi - lo < width - 0.002) return false;
  const double want = std::min(hi - lo, std::max(width, min_width));
  double t0 = std::max(-half, lo), t1 = std::min(half, hi);
  const double grow = want - (t1 - t0);
  t0 -= 0.5 * grow;
  t1 += 0.5 * grow;
  if (t0 < lo) t1 += lo - t0, t0 = lo;
  if (t1 > hi) t0 -= t1 - hi, t1 = hi;
  if (std::abs(t0 + half) < 1e-6 && std::abs(t1 - half) < 1e-6) return false;
  door.a = m + t0 * d;
  door.b = m + t1 * d;
  return true;
}

}  // namespace zsn::scenes
