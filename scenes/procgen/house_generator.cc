#include "scenes/procgen/house_generator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "scenes/grid/floor_grid.h"
#include "core/rng.h"
#include "core/error.h"

namespace zsn::scenes {
namespace {

using api::RoomType;

struct Rect {
  double x0, y0, x1, y1;
  RoomType type;
};

struct Door {
  int a, b;        // rect indices; b = -1 for the front door
  int side;        // for the front door: 0 west, 1 south
  double width;
};

// Room areas in m² (floor inside walls), uniform in [lo, hi].
std::pair<double, double> AreaRange(RoomType t) {
  switch (t) {
    case RoomType::kBedroom: return {10.0, 18.0};
    case RoomType::kBathroom: return {4.0, 8.0};
    case RoomType::kKitchen: return {8.0, 16.0};
    case RoomType::kLivingRoom: return {20.0, 40.0};
    case RoomType::kDiningRoom: return {10.0, 18.0};
    case RoomType::kOffice: return {8.0, 14.0};
    case RoomType::kLaundry: return {4.0, 7.0};
    case RoomType::kCloset: return {3.0, 5.0};
    case RoomType::kEntryway: return {4.0, 8.0};
    default: return {6.0, 10.0};
  }
}

std::vector<RoomType> RoomProgram(Rng& rng, const HouseGeneratorConfig& c) {
  const int n = rng.Int(std::max(4, c.min_rooms), std::min(15, c.max_rooms));
  const int bedrooms = n <= 5 ? 1 : n <= 7 ? rng.Int(1, 2) : n <= 10 ? rng.Int(2, 3) : rng.Int(3, 4);
  std::vector<RoomType> p = {RoomType::kLivingRoom, RoomType::kKitchen, RoomType::kBathroom};
  for (int i = 0; i < bedrooms; ++i) p.push_back(RoomType::kBedroom);
  if (n >= 5) p.push_back(RoomType::kHallway);
  if (n >= 6) p.push_back(RoomType::kDiningRoom);
  if (n >= 7) p.push_back(RoomType::kEntryway);
  int baths = 1, offices = 0, laundry = 0, closets = 0;
  while (static_cast<int>(p.size()) < n) {
    std::vector<double> w = {baths < 1 + bedrooms / 2 + (n > 11) ? 2.0 : 0.0, offices < 2 ? 1.0 : 0.0,
                             laundry < 1 ? 1.0 : 0.0, closets < bedrooms ? 1.5 : 0.0};
    if (w[0] + w[1] + w[2] + w[3] == 0.0) {
      p.push_back(RoomType::kBedroom);
      continue;
    }
    switch (rng.Pick(w)) {
      case 0: p.push_back(RoomType::kBathroom); ++baths; break;
      case 1: p.push_back(RoomType::kOffice); ++offices; break;
      case 2: p.push_back(RoomType::kLaundry); ++laundry; break;
      default: p.push_back(RoomType::kCloset); ++closets; break;
    }
  }
  return p;
}

constexpr double kMinRoomWidth = 1.8;  // m: a door, its frame and a turning robot

// Lays rooms of the given areas along a strip [x, x + length] x [y0, y1]:
// widths area / depth, at least kMinRoomWidth, stretched to fill the length
// (which is at least their sum).
void LayStrip(std::vector<Rect>& rects, const std::vector<std::pair<RoomType, double>>& rooms, double x,
              double length, double y0, double y1) {
  std::vector<double> widths;
  double total = 0.0;
  for (const auto& r : rooms) {
    widths.push_back(std::max(kMinRoomWidth, r.second / (y1 - y0)));
    total += widths.back();
  }
  double cursor = x;
  for (size_t i = 0; i < rooms.size(); ++i) {
    const double w = i + 1 == rooms.size() ? x + length - cursor : length * widths[i] / total;
    rects.push_back({cursor, y0, cursor + w, y1, rooms[i].first});
    cursor += w;
  }
}

// The shared stretch of two rectangles' edges, or none.
bool SharedEdge(const Rect& a, const Rect& b, Vec2* p, Vec2* q) {
  constexpr double eps = 1e-6;
  if (std::abs(a.x1 - b.x0) < eps || std::abs(a.x0 - b.x1) < eps) {
    const double x = std::abs(a.x1 - b.x0) < eps ? a.x1 : a.x0;
    const double lo = std::max(a.y0, b.y0), hi = std::min(a.y1, b.y1);
    if (hi - lo < eps) return false;
    *p = Vec2(x, lo);
    *q = Vec2(x, hi);
    return true;
  }
  if (std::abs(a.y1 - b.y0) < eps || std::abs(a.y0 - b.y1) < eps) {
    const double y = std::abs(a.y1 - b.y0) < eps ? a.y1 : a.y0;
    const double lo = std::max(a.x0, b.x0), hi = std::min(a.x1, b.x1);
    if (hi - lo < eps) return false;
    *p = Vec2(lo, y);
    *q = Vec2(hi, y);
    return true;
  }
  return false;
}

}  // namespace

namespace {

// The house as axis-aligned rooms before it is placed: the rooms, the doors
// between them, its extent, and where its parts are.
struct RectPlan {
  std::vector<Rect> rects;
  std::vector<Door> doors;
  double width = 0.0, depth = 0.0;  // the extent (scaled by ScaleToArea)
  bool hallway = false;
  double hall_w = 0.0;
  int living = -1, hall = -1, entry = -1, front_room = -1;
  size_t first_top = 0, first_bottom = 0;  // the private strips' first rects
};

// The room program, the private rooms in strips along the hallway (or one
// strip), the public zone beside them.
RectPlan PlanRooms(Rng& rng, const HouseGeneratorConfig& c) {
  RectPlan plan;
  const std::vector<RoomType> program = RoomProgram(rng, c);
  std::map<RoomType, std::vector<double>> areas;
  for (RoomType t : program) {
    auto [lo, hi] = AreaRange(t);
    areas[t].push_back(c.room_scale * rng.Uniform(lo, hi));
  }
  auto take = [&](RoomType t) {
    auto& v = areas[t];
    const double a = v.back();
    v.pop_back();
    return a;
  };
  auto count = [&](RoomType t) { return static_cast<int>(std::count(program.begin(), program.end(), t)); };
  const bool hallway = plan.hallway = count(RoomType::kHallway) > 0;

  // Private rooms, largest first, shared between the two sides of the hallway.
  std::vector<std::pair<RoomType, double>> priv;
  for (RoomType t : {RoomType::kBedroom, RoomType::kBathroom, RoomType::kOffice, RoomType::kLaundry,
                     RoomType::kCloset}) {
    for (int i = count(t); i > 0; --i) priv.push_back({t, take(t)});
  }
  std::sort(priv.begin(), priv.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::pair<RoomType, double>> top, bottom;
  double top_area = 0.0, bottom_area = 0.0;
  // Some larger houses have a single-loaded hallway: every private room on one side.
  // (only while that hallway stays under 16 m, as in ranch-style houses).
  double single_length = 0.0;
  for (const auto& r : priv) single_length += std::max(kMinRoomWidth, r.second / 3.6);
  const bool single_loaded = rng.Bernoulli(0.35) && hallway && priv.size() >= 4 && single_length <= 16.0;
  for (const auto& r : priv) {
    if (!hallway || single_loaded || top_area <= bottom_area) {
      top.push_back(r);
      top_area += r.second;
    } else {
      bottom.push_back(r);
      bottom_area += r.second;
    }
  }
  // Small rooms should not all end at one side: shuffle each side's order.
  for (auto* side : {&top, &bottom}) {
    for (size_t i = side->size(); i > 1; --i) std::swap((*side)[i - 1], (*side)[rng.Int(0, static_cast<int>(i) - 1)]);
  }
  const double hall_w = plan.hall_w = hallway ? rng.Uniform(1.2, 1.6) : 0.0;
  const double depth_top = std::clamp(std::sqrt(top_area / std::max<size_t>(1, top.size())) * rng.Uniform(1.0, 1.3), 2.8, 4.6);
  const double depth_bottom = bottom.empty() ? 0.0 : std::clamp(std::sqrt(bottom_area / bottom.size()) * rng.Uniform(1.0, 1.3), 2.8, 4.6);
  auto strip_length = [](const std::vector<std::pair<RoomType, double>>& side, double depth) {
    double len = 0.0;
    for (const auto& r : side) len += std::max(kMinRoomWidth, r.second / depth);
    return len;
  };
  const double length = std::max(strip_length(top, depth_top), strip_length(bottom, depth_bottom));
  const double depth = plan.depth = depth_bottom + hall_w + depth_top;

  // Public zone: the living room along the private zone, the rest stacked beside it.
  std::vector<std::pair<RoomType, double>> stack;
  if (count(RoomType::kEntryway)) stack.push_back({RoomType::kEntryway, take(RoomType::kEntryway)});
  if (count(RoomType::kDiningRoom)) stack.push_back({RoomType::kDiningRoom, take(RoomType::kDiningRoom)});
  stack.push_back({RoomType::kKitchen, take(RoomType::kKitchen)});
  double stack_area = 0.0;
  for (const auto& r : stack) stack_area += r.second;
  const double stack_w = std::clamp(stack_area / depth, 2.6, 5.5);
  const double living_w = std::clamp(take(RoomType::kLivingRoom) / depth, 3.2, 8.0);

  std::vector<Rect>& rects = plan.rects;
  {
    // Column of kitchen, dining, entryway from the north: kitchen on top.
    // Heights in proportion to area, each at least kMinRoomWidth.
    std::vector<std::pair<RoomType, double>> order(stack.rbegin(), stack.rend());  // kitchen first
    std::vector<double> heights;
    double total = 0.0;
    for (const auto& r : order) {
      heights.push_back(std::max(kMinRoomWidth * 1.2, depth * r.second / stack_area));
      total += heights.back();
    }
    double y = depth;
    for (size_t i = 0; i < order.size(); ++i) {
      const double h = i + 1 == order.size() ? y : depth * heights[i] / total;
      rects.push_back({0.0, y - h, stack_w, y, order[i].first});
      y -= h;
    }
  }
  plan.living = static_cast<int>(rects.size());
  rects.push_back({stack_w, 0.0, stack_w + living_w, depth, RoomType::kLivingRoom});
  const double x_priv = stack_w + living_w;
  plan.width = x_priv + length;
  if (hallway) {
    plan.hall = static_cast<int>(rects.size());
    rects.push_back({x_priv, depth_bottom, x_priv + length, depth_bottom + hall_w, RoomType::kHallway});
  }
  plan.first_top = rects.size();
  LayStrip(rects, top, x_priv, length, depth - depth_top, depth);
  plan.first_bottom = rects.size();
  if (!bottom.empty()) LayStrip(rects, bottom, x_priv, length, 0.0, depth_bottom);

  return plan;
}

// The doors between the rects, the en-suite doors and the front door.
void PlanDoors(Rng& rng, const HouseGeneratorConfig& c, RectPlan* plan) {
  std::vector<Door>& doors = plan->doors;
  const std::vector<Rect>& rects = plan->rects;
  const int living = plan->living, hall = plan->hall;
  const size_t first_top = plan->first_top, first_bottom = plan->first_bottom;
  const bool hallway = plan->hallway;
  const double hall_w = plan->hall_w;
  auto index_of = [&](RoomType t) {
    for (size_t i = 0; i < rects.size(); ++i) {
      if (rects[i].type == t) return static_cast<int>(i);
    }
    return -1;
  };
  const int kitchen = index_of(RoomType::kKitchen);
  const int dining = index_of(RoomType::kDiningRoom);
  const int entry = plan->entry = index_of(RoomType::kEntryway);
  for (int i = 0; i < living; ++i) {
    if (i == kitchen && dining >= 0) continue;  // the kitchen opens onto the dining room
    doors.push_back({i, living, 0, i == dining ? 1.6 : c.door_width});
  }
  if (dining >= 0) doors.push_back({kitchen, dining, 0, 1.2});
  if (hallway) {
    doors.push_back({hall, living, 0, std::min(1.0, hall_w - 0.2)});
    for (size_t i = first_top; i < rects.size(); ++i) doors.push_back({static_cast<int>(i), hall, 0, c.door_width});
  } else {
    // One strip: the first room opens onto the living room, each next one onto the one before.
    for (size_t i = first_top; i < first_bottom; ++i) {
      doors.push_back({static_cast<int>(i), i == first_top ? living : static_cast<int>(i) - 1, 0, c.door_width});
    }
  }
  // A bedroom next to a bathroom on the same side sometimes shares an en-suite door.
  for (size_t i = first_top; i + 1 < rects.size(); ++i) {
    const RoomType a = rects[i].type, b = rects[i + 1].type;
    if (hallway && ((a == RoomType::kBedroom && b == RoomType::kBathroom) ||
                    (a == RoomType::kBathroom && b == RoomType::kBedroom)) &&
        i + 1 != first_bottom && rng.Bernoulli(0.3)) {
      doors.push_back({static_cast<int>(i), static_cast<int>(i) + 1, 0, 0.8});
    }
  }
  plan->front_room = entry >= 0 ? entry : living;
  doors.push_back({plan->front_room, -1, entry >= 0 ? 0 : 1, c.front_door_width});
}

// Scales the rects into the area range if needed (sizes only; door widths stay).
void ScaleToArea(const HouseGeneratorConfig& c, RectPlan* plan) {
  double area = 0.0;
  for (const Rect& r : plan->rects) area += (r.x1 - r.x0) * (r.y1 - r.y0);
  const double target = std::clamp(area, c.min_area * 1.08, c.max_area * 0.97);
  const double s = std::sqrt(target / area);
  for (Rect& r : plan->rects) {
    r.x0 *= s;
    r.y0 *= s;
    r.x1 *= s;
    r.y1 *= s;
  }
  plan->width *= s;
  plan->depth *= s;
}

// A random mirror and quarter turn, the same for everything.
struct HousePlacement {
  bool flip_x = false, flip_y = false, turn = false;
  double width = 0.0, depth = 0.0;
  Vec2 operator()(Vec2 p) const {
    if (flip_x) p.x() = width - p.x();
    if (flip_y) p.y() = depth - p.y();
    if (turn) p = Vec2(depth - p.y(), p.x());
    return p;
  }
};

bool OnBoundary(double v, double hi) { return std::abs(v) < 1e-6 || std::abs(v - hi) < 1e-6; }

// The id of the wall through `m` (-1: none).
int WallAt(const Layout& layout, const Vec2& m) {
  for (const Wall& w : layout.walls) {
    const Vec2 d = (w.b - w.a).normalized();
    const double t = (m - w.a).dot(d);
    if (std::abs((m - w.a).dot(Vec2(-d.y(), d.x()))) < 2e-3 && t >= -2e-3 && t <= (w.b - w.a).norm() + 2e-3) return w.id;
  }
  return -1;
}

// The rooms, inset by half the walls' thickness.
void AddRooms(const RectPlan& plan, const HousePlacement& place, const HouseGeneratorConfig& c, Layout* out) {
  Layout& layout = *out;
  const std::vector<Rect>& rects = plan.rects;
  const double width_all = plan.width, depth_all = plan.depth;
  auto on_boundary = OnBoundary;
  for (size_t i = 0; i < rects.size(); ++i) {
    const Rect& r = rects[i];
    auto inset = [&](double v, double hi) { return 0.5 * (on_boundary(v, hi) ? c.exterior_wall : c.interior_wall); };
    const double x0 = r.x0 + inset(r.x0, width_all), x1 = r.x1 - inset(r.x1, width_all);
    const double y0 = r.y0 + inset(r.y0, depth_all), y1 = r.y1 - inset(r.y1, depth_all);
    Room room;
    room.id = static_cast<int>(i);
    room.type = r.type;
    room.source_label = std::string(api::RoomTypeName(r.type));
    room.polygon = {place({x0, y0}), place({x1, y0}), place({x1, y1}), place({x0, y1})};
    if (SignedArea(room.polygon) < 0) std::reverse(room.polygon.begin(), room.polygon.end());
    layout.rooms.push_back(room);
  }
}

// Walls: every room edge, merged per line.
void AddWalls(const RectPlan& plan, const HousePlacement& place, const HouseGeneratorConfig& c, Layout* out) {
  Layout& layout = *out;
  const double width_all = plan.width, depth_all = plan.depth;
  auto on_boundary = OnBoundary;
  std::map<std::pair<int, long>, std::vector<std::pair<double, double>>> lines;  // (axis, coord mm) -> spans
  for (const Rect& r : plan.rects) {
    auto key = [](int axis, double v) { return std::make_pair(axis, std::lround(v * 1000.0)); };
    lines[key(0, r.y0)].push_back({r.x0, r.x1});  // axis 0: along x at y
    lines[key(0, r.y1)].push_back({r.x0, r.x1});
    lines[key(1, r.x0)].push_back({r.y0, r.y1});  // axis 1: along y at x
    lines[key(1, r.x1)].push_back({r.y0, r.y1});
  }
  for (auto& [key, spans] : lines) {
    std::sort(spans.begin(), spans.end());
    std::vector<std::pair<double, double>> merged;
    for (const auto& sp : spans) {
      if (!merged.empty() && sp.first <= merged.back().second + 1e-6) merged.back().second = std::max(merged.back().second, sp.second);
      else merged.push_back(sp);
    }
    const double v = key.second / 1000.0;
    const bool exterior = on_boundary(v, key.first == 0 ? depth_all : width_all);
    for (const auto& sp : merged) {
      Wall w;
      w.id = static_cast<int>(layout.walls.size());
      const Vec2 a = key.first == 0 ? Vec2(sp.first, v) : Vec2(v, sp.first);
      const Vec2 b = key.first == 0 ? Vec2(sp.second, v) : Vec2(v, sp.second);
      w.a = place(a);
      w.b = place(b);
      w.thickness = exterior ? c.exterior_wall : c.interior_wall;
      w.exterior = exterior;
      layout.walls.push_back(w);
    }
  }
}

// The planned doors on their shared edges.
void AddDoors(Rng& rng, const RectPlan& plan, const HousePlacement& place, Layout* out) {
  Layout& layout = *out;
  const std::vector<Rect>& rects = plan.rects;
  auto wall_of = [&](const Vec2& m) { return WallAt(layout, m); };
  for (const Door& d : plan.doors) {
    Vec2 p, q;
    if (d.b >= 0) {
      if (!SharedEdge(rects[d.a], rects[d.b], &p, &q)) continue;
    } else {
      const Rect& r = rects[d.a];
      if (d.side == 0) {
        p = Vec2(r.x0, r.y0);
        q = Vec2(r.x0, r.y1);
      } else {
        p = Vec2(r.x0, r.y0);
        q = Vec2(r.x1, r.y0);
      }
    }
    const double len = (q - p).norm();
    const double width = std::min(d.width, len - 0.3);
    if (width < 0.7) continue;
    const Vec2 dir = (q - p) / len;
    // Anywhere along the shared edge, 15 cm clear of its ends.
    const double t = rng.Uniform(0.15 + 0.5 * width, len - 0.15 - 0.5 * width);
    Opening o;
    o.id = static_cast<int>(layout.doors.size());
    o.a = place(p + (t - 0.5 * width) * dir);
    o.b = place(p + (t + 0.5 * width) * dir);
    o.wall = wall_of(place(p + t * dir));
    o.rooms = d.b >= 0 ? std::vector<int>{d.a, d.b} : std::vector<int>{d.a};
    o.exterior = d.b < 0;
    o.height = 2.1;
    if (o.exterior) layout.exterior_door = o.id;
    layout.doors.push_back(o);
  }
}

// Windows on the longest outer edge of each room that has daylight.
void AddWindows(const RectPlan& plan, const HousePlacement& place, Layout* out) {
  Layout& layout = *out;
  const std::vector<Rect>& rects = plan.rects;
  const double width_all = plan.width, depth_all = plan.depth;
  const int front_room = plan.front_room, entry = plan.entry;
  auto on_boundary = OnBoundary;
  auto wall_of = [&](const Vec2& m) { return WallAt(layout, m); };
  for (size_t i = 0; i < rects.size(); ++i) {
    const Rect& r = rects[i];
    if (r.type == RoomType::kHallway || r.type == RoomType::kCloset) continue;
    const std::pair<Vec2, Vec2> edges[4] = {{{r.x0, r.y0}, {r.x1, r.y0}}, {{r.x1, r.y0}, {r.x1, r.y1}},
                                             {{r.x1, r.y1}, {r.x0, r.y1}}, {{r.x0, r.y1}, {r.x0, r.y0}}};
    int best = -1;
    double best_len = 0.0;
    for (int k = 0; k < 4; ++k) {
      const auto& [p, q] = edges[k];
      const bool outer = (k % 2 == 0) ? on_boundary(p.y(), depth_all) : on_boundary(p.x(), width_all);
      const bool has_front = static_cast<int>(i) == front_room && ((k == 3 && entry >= 0) || (k == 0 && entry < 0));
      if (outer && !has_front && (q - p).norm() > best_len) {
        best = k;
        best_len = (q - p).norm();
      }
    }
    if (best < 0 || best_len < 1.2) continue;
    const auto& [p, q] = edges[best];
    const double w = std::min(r.type == RoomType::kLivingRoom ? 2.0 : 1.2, 0.5 * best_len);
    const Vec2 m = 0.5 * (p + q), dir = (q - p).normalized();
    Opening o;
    o.id = static_cast<int>(layout.windows.size());
    o.a = place(m - 0.5 * w * dir);
    o.b = place(m + 0.5 * w * dir);
    o.wall = wall_of(place(m));
    o.rooms = {static_cast<int>(i)};
    o.exterior = true;
    o.sill = r.type == RoomType::kBathroom ? 1.4 : 0.9;
    o.height = r.type == RoomType::kBathroom ? 0.6 : 1.2;
    layout.windows.push_back(o);
  }
}

}  // namespace

Layout GenerateHouse(uint64_t seed, const HouseGeneratorConfig& c, const std::string& name) {
  if (c.min_rooms > c.max_rooms || c.max_rooms < 4 || c.min_rooms > 15) {
    throw Error("house generator: rooms must lie in 4..15 with min_rooms <= max_rooms");
  }
  Rng rng(seed);
  RectPlan plan = PlanRooms(rng, c);
  PlanDoors(rng, c, &plan);
  ScaleToArea(c, &plan);
  HousePlacement place;
  place.flip_x = rng.Bernoulli(0.5);
  place.flip_y = rng.Bernoulli(0.5);
  place.turn = rng.Bernoulli(0.5);
  place.width = plan.width;
  place.depth = plan.depth;
  Layout layout;
  layout.name = name.empty() ? "procgen-" + std::to_string(seed) : name;
  layout.source = "procgen";
  layout.source_id = "seed " + std::to_string(seed);
  layout.wall_height = c.wall_height;
  AddRooms(plan, place, c, &layout);
  AddWalls(plan, place, c, &layout);
  AddDoors(rng, plan, place, &layout);
  AddWindows(plan, place, &layout);
  return layout;
}

HouseRules CheckHouseRules(const Layout& layout, double robot_radius) {
  HouseRules rules;
  const size_t n = layout.rooms.size();
  std::vector<std::set<int>> adj(n);
  int exterior = 0;
  for (const Opening& d : layout.doors) {
    if (d.exterior) ++exterior;
    if (d.rooms.size() == 2) {
      const int a = RoomIndex(layout, d.rooms[0]), b = RoomIndex(layout, d.rooms[1]);
      if (a >= 0 && b >= 0) {
        adj[a].insert(b);
        adj[b].insert(a);
      }
    }
  }
  auto type = [&](int i) { return layout.rooms[i].type; };
  rules.one_exterior_door = exterior == 1 && layout.exterior_door >= 0;
  for (size_t k = 0; k < n; ++k) {
    if (type(k) != RoomType::kKitchen) continue;
    for (size_t d = 0; d < n; ++d) {
      if (type(d) != RoomType::kDiningRoom) continue;
      rules.has_dining = true;
      if (!adj[k].count(static_cast<int>(d))) rules.kitchen_next_to_dining = false;
    }
  }
  for (size_t b = 0; b < n; ++b) {
    if (type(b) != RoomType::kBedroom) continue;
    // Through hallways only (or directly).
    std::vector<bool> seen(n, false);
    std::vector<int> stack = {static_cast<int>(b)};
    seen[b] = true;
    bool found = false;
    while (!stack.empty() && !found) {
      const int i = stack.back();
      stack.pop_back();
      for (int j : adj[i]) {
        if (seen[j]) continue;
        seen[j] = true;
        if (type(j) == RoomType::kBathroom) found = true;
        if (type(j) == RoomType::kHallway) stack.push_back(j);
      }
    }
    if (!found) rules.bathroom_from_each_bedroom = false;
  }
  for (size_t h = 0; h < n; ++h) {
    if (type(h) != RoomType::kHallway) continue;
    rules.has_hallway = true;
    bool public_room = false;
    for (int j : adj[h]) {
      const RoomType t = type(j);
      public_room |= t == RoomType::kLivingRoom || t == RoomType::kDiningRoom || t == RoomType::kKitchen ||
                     t == RoomType::kEntryway;
    }
    if (!public_room || adj[h].size() < 2) rules.hallways_join_zones = false;
  }
  rules.every_room_reachable = RoomsUnreachableThroughDoors(layout).empty() &&
                               CheckReachability(layout, FloorGrid::Rasterize(layout), robot_radius).unreachable_rooms.empty();
  return rules;
}

}  // namespace zsn::scenes
