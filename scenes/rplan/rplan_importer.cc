#include "scenes/rplan/rplan_importer.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "scenes/grid/floor_grid.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::scenes {
namespace {

using nlohmann::json;

constexpr int kFrontDoor = 15;
constexpr int kInteriorDoor = 17;

struct Box {
  double x0, y0, x1, y1;
  double Long() const { return std::max(x1 - x0, y1 - y0); }
  double Short() const { return std::min(x1 - x0, y1 - y0); }
};

ImportOutcome Reject(std::string reason) {
  ImportOutcome out;
  out.reason = std::move(reason);
  return out;
}

// An array whose first `n` entries (at least) are numbers.
bool LeadingNumbers(const json& a, size_t n) {
  if (!a.is_array() || a.size() < n) return false;
  for (size_t i = 0; i < n; ++i) {
    if (!a[i].is_number()) return false;
  }
  return true;
}

// One plan on its way in: its room codes, boxes and outlines as read, the scale
// and wall thickness found from its doors, and the layout built from them.
struct RplanImport {
  explicit RplanImport(const RplanOptions& options) : opt(options) {}

  const RplanOptions& opt;
  std::vector<int> codes;
  std::vector<Box> bx;
  std::vector<std::vector<Vec2>> loops;  // one outline per room_type entry, pixels
  double scale = 0.0;      // metres per pixel
  double thickness = 0.0;  // walls, metres
  Layout layout;

  // A point of the 256 x 256 image in metres, y north.
  Vec2 ToMetres(const Vec2& p) const {
    const double max_y = 256.0;
    return Vec2(p.x() * scale, (max_y - p.y()) * scale);
  }
  // The id of the first room whose outline holds `p`, or -1.
  int RoomAt(const Vec2& p) const {
    for (const Room& r : layout.rooms) {
      if (Contains(r.polygon, p)) return r.id;
    }
    return -1;
  }
};

// Reads the room codes and boxes, one per room or door; a malformed entry is a
// FormatError naming `where` and the entry.
void ReadCodesAndBoxes(const json& types, const json& boxes, const std::string& where, RplanImport& plan) {
  if (types.size() != boxes.size()) {
    throw FormatError(where + ": room_type has " + std::to_string(types.size()) + " entries but boxes " +
                      std::to_string(boxes.size()));
  }
  for (size_t i = 0; i < types.size(); ++i) {
    if (!types[i].is_number_integer() || types[i].get<int64_t>() < 0 || types[i].get<int64_t>() > 1000) {
      throw FormatError(where + ": room_type[" + std::to_string(i) + "]: expected an RPLAN room code (an integer)");
    }
    plan.codes.push_back(types[i].get<int>());
    const json& b = boxes[i];
    if (!LeadingNumbers(b, 4) || b.size() != 4) {
      throw FormatError(where + ": boxes[" + std::to_string(i) + "]: expected [x0, y0, x1, y1]");
    }
    plan.bx.push_back({b[0].get<double>(), b[1].get<double>(), b[2].get<double>(), b[3].get<double>()});
  }
}

// Chains the edges into the outline of each room and door; edges that do not
// close, or close into the wrong number of outlines, are a FormatError.
void ChainOutlines(const json& edges, const std::string& where, RplanImport& plan) {
  // Outlines: edges chained into closed loops, one per room_type entry.
  std::vector<std::vector<Vec2>>& loops = plan.loops;
  std::vector<Vec2> current;
  for (size_t i = 0; i < edges.size(); ++i) {
    const json& e = edges[i];
    if (!LeadingNumbers(e, 4)) {
      throw FormatError(where + ": edges[" + std::to_string(i) + "]: expected [x0, y0, x1, y1, ...]");
    }
    const Vec2 a(e[0].get<double>(), e[1].get<double>());
    const Vec2 b(e[2].get<double>(), e[3].get<double>());
    if (current.empty()) current.push_back(a);
    current.push_back(b);
    if ((b - current.front()).norm() < 1e-6) {
      current.pop_back();
      loops.push_back(current);
      current.clear();
    }
  }
  if (!current.empty()) throw FormatError(where + ": edges: the last outline does not close");
  if (loops.size() != plan.codes.size()) {
    throw FormatError(where + ": edges form " + std::to_string(loops.size()) + " outlines for " +
                      std::to_string(plan.codes.size()) + " room_type entries");
  }
}

// Reads the plan's JSON: room codes, boxes and outlines; a file that does not
// parse is a FormatError naming `where`.
void ReadPlan(const std::string& text, const std::string& where, RplanImport& plan) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw FormatError(where + ": not valid JSON: " + e.what());
  }
  for (const char* key : {"room_type", "boxes", "edges"}) {
    if (!root.contains(key) || !root[key].is_array()) {
      throw FormatError(where + ": missing array '" + std::string(key) + "'");
    }
  }
  const json& types = root["room_type"];
  const json& boxes = root["boxes"];
  const json& edges = root["edges"];
  ReadCodesAndBoxes(types, boxes, where, plan);
  ChainOutlines(edges, where, plan);
}

// Finds the metres per pixel (from the median interior door) and the wall
// thickness; false when the plan has no interior door to measure.
bool MeasureDoors(RplanImport& plan) {
  const std::vector<int>& codes = plan.codes;
  const std::vector<Box>& bx = plan.bx;
  std::vector<double> door_lengths;
  for (size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] == kInteriorDoor) door_lengths.push_back(bx[i].Long());
  }
  if (door_lengths.empty()) return false;
  std::nth_element(door_lengths.begin(), door_lengths.begin() + door_lengths.size() / 2, door_lengths.end());
  const double scale = plan.opt.door_width / door_lengths[door_lengths.size() / 2];
  plan.scale = scale;
  // Wall thickness: the gap between rooms, i.e. a door box's depth plus the
  // pixel either side that RPLAN leaves.
  std::vector<double> depths;
  for (size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] == kInteriorDoor) depths.push_back(bx[i].Short() + 2.0);
  }
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  plan.thickness = std::clamp(depths[depths.size() / 2] * scale, 0.08, 0.4);
  return true;
}

// Starts the layout and adds a room for each outline that is not a door (tiny
// outlines left out).
void AddRooms(const std::string& name, const std::string& where, RplanImport& plan) {
  const std::vector<int>& codes = plan.codes;
  Layout& layout = plan.layout;
  layout.name = name;
  layout.source = "rplan";
  layout.source_id = where;
  layout.wall_height = plan.opt.wall_height;
  for (size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] == kFrontDoor || codes[i] == kInteriorDoor) continue;
    const auto type = api::RoomTypeFromRplanCode(codes[i]);
    Room room;
    room.id = static_cast<int>(layout.rooms.size());
    room.type = type.value_or(api::RoomType::kOther);
    room.source_label = std::to_string(codes[i]);
    for (const Vec2& p : plan.loops[i]) room.polygon.push_back(plan.ToMetres(p));
    if (SignedArea(room.polygon) < 0) std::reverse(room.polygon.begin(), room.polygon.end());
    if (Area(room.polygon) < 0.1) continue;
    layout.rooms.push_back(std::move(room));
  }
}

// Walls along every room edge, centred half a wall outside it. The mesh
// lengthens a wall by half its thickness at each end so that corners close;
// at an inside (reflex) corner of a room that would reach half a wall into
// the room, so such an end is pulled back by as much. Where a neighbour's
// wall already lies on the same line (their edges need not be of one
// length), only the part not yet covered is added.
void AddWalls(RplanImport& plan) {
  const double thickness = plan.thickness;
  Layout& layout = plan.layout;
  for (const Room& r : layout.rooms) {
    const size_t n = r.polygon.size();
    auto turn = [&](size_t k) {  // > 0 at a convex vertex of the counter-clockwise polygon
      const Vec2 p = r.polygon[(k + n - 1) % n], c = r.polygon[k], q = r.polygon[(k + 1) % n];
      return (c - p).x() * (q - c).y() - (c - p).y() * (q - c).x();
    };
    for (size_t k = 0; k < n; ++k) {
      const Vec2 a = r.polygon[k];
      const Vec2 b = r.polygon[(k + 1) % n];
      if ((b - a).norm() < 1e-6) continue;
      const Vec2 d = (b - a).normalized();
      const Vec2 out(d.y(), -d.x());  // outward for a counter-clockwise polygon
      const Vec2 wa = a + 0.5 * thickness * out + (turn(k) < -1e-9 ? 0.5 * thickness : 0.0) * d;
      const Vec2 wb = b + 0.5 * thickness * out - (turn((k + 1) % n) < -1e-9 ? 0.5 * thickness : 0.0) * d;
      const double len = (wb - wa).dot(d);
      if (len < 1e-3) continue;
      // The parts of [0, len] along d that no wall on this line covers yet.
      std::vector<std::pair<double, double>> covered;
      for (const Wall& o : layout.walls) {
        const Vec2 od = o.b - o.a;
        if (std::abs(od.normalized().dot(d)) < 0.999) continue;
        if (std::abs((o.a - wa).dot(out)) > 0.02 || std::abs(o.thickness - thickness) > 1e-9) continue;
        double t0 = (o.a - wa).dot(d), t1 = (o.b - wa).dot(d);
        if (t0 > t1) std::swap(t0, t1);
        covered.push_back({t0, t1});
      }
      std::sort(covered.begin(), covered.end());
      std::vector<std::pair<double, double>> pieces;
      double cursor = 0.0;
      for (const auto& [t0, t1] : covered) {
        if (t0 > cursor) pieces.push_back({cursor, std::min(t0, len)});
        cursor = std::max(cursor, t1);
        if (cursor >= len) break;
      }
      if (cursor < len) pieces.push_back({cursor, len});
      for (const auto& [t0, t1] : pieces) {
        if (t1 - t0 < 0.02) continue;
        Wall w;
        w.a = wa + t0 * d;
        w.b = wa + t1 * d;
        w.thickness = thickness;
        const Vec2 m = 0.5 * (w.a + w.b);
        w.exterior = plan.RoomAt(m + (0.5 * thickness + 0.1) * out) < 0;
        w.id = static_cast<int>(layout.walls.size());
        layout.walls.push_back(w);
      }
    }
  }
}

// Adds a door for each door box, joining the rooms on either side of it (the
// front door: the room on one side), fitted to them and tied to its wall.
void AddDoors(RplanImport& plan) {
  const std::vector<int>& codes = plan.codes;
  const double scale = plan.scale;
  const double thickness = plan.thickness;
  Layout& layout = plan.layout;
  // Doors: the long axis of each door box.
  for (size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] != kFrontDoor && codes[i] != kInteriorDoor) continue;
    const Box& b = plan.bx[i];
    const bool along_x = (b.x1 - b.x0) >= (b.y1 - b.y0);
    const double cy = 0.5 * (b.y0 + b.y1), cx = 0.5 * (b.x0 + b.x1);
    Opening o;
    o.a = plan.ToMetres(along_x ? Vec2(b.x0, cy) : Vec2(cx, b.y0));
    o.b = plan.ToMetres(along_x ? Vec2(b.x1, cy) : Vec2(cx, b.y1));
    if (o.width() < 1e-6) continue;
    const Vec2 d = (o.b - o.a).normalized();
    const Vec2 n(-d.y(), d.x());
    const Vec2 m = 0.5 * (o.a + o.b);
    const double off = 0.5 * b.Short() * scale + thickness;
    const int s0 = plan.RoomAt(m + off * n);
    const int s1 = plan.RoomAt(m - off * n);
    o.exterior = codes[i] == kFrontDoor;
    if (o.exterior) {
      const int r = s0 >= 0 ? s0 : s1;
      if (r < 0) continue;
      o.rooms = {r};
    } else {
      if (s0 < 0 || s1 < 0 || s0 == s1) continue;
      o.rooms = {s0, s1};
    }
    // RPLAN's door pixels place a door but hardly measure it (a pixel is about
    // a tenth of a door): a door is fitted to the stretch where the rooms it
    // joins face each other (moved out of a corner, widened to min_door_width).
    FitDoor(o, plan.opt.min_door_width, [&](const Vec2& p) {
      for (const double side : {1.0, -1.0}) {
        const int want = side > 0 ? s0 : s1;
        const int got = plan.RoomAt(p + side * off * n);
        if (want >= 0 ? got != want : got >= 0) return false;
      }
      return true;
    });
    // The wall nearest its middle, parallel to it.
    double best = 1e9;
    for (const Wall& w : layout.walls) {
      const Vec2 wd = (w.b - w.a).normalized();
      if (std::abs(wd.dot(d)) < 0.99) continue;
      const double t = (m - w.a).dot(wd);
      if (t < -0.05 || t > (w.b - w.a).norm() + 0.05) continue;
      const double dist = std::abs((m - w.a).dot(Vec2(-wd.y(), wd.x())));
      if (dist < best && dist < thickness) {
        best = dist;
        o.wall = w.id;
      }
    }
    o.id = static_cast<int>(layout.doors.size());
    if (o.exterior && layout.exterior_door < 0) layout.exterior_door = o.id;
    layout.doors.push_back(o);
  }
}

}  // namespace

ImportOutcome ImportRplan(const std::string& text, const std::string& name, const std::string& where,
                          const RplanOptions& opt) {
  RplanImport plan(opt);
  ReadPlan(text, where, plan);
  if (!MeasureDoors(plan)) return Reject("no interior doors (the scale comes from door widths)");
  AddRooms(name, where, plan);
  if (plan.layout.rooms.empty()) return Reject("no rooms");
  AddWalls(plan);
  AddDoors(plan);
  Layout& layout = plan.layout;
  if (layout.exterior_door < 0) return Reject("no exterior door");
  const std::vector<int> cut_off = RoomsUnreachableThroughDoors(layout);
  if (!cut_off.empty()) {
    std::string ids;
    for (int id : cut_off) ids += (ids.empty() ? "" : " ") + layout.rooms[RoomIndex(layout, id)].source_label + "#" + std::to_string(id);
    return Reject("unreachable rooms: " + ids);
  }
  ImportOutcome out;
  out.ok = true;
  out.layout = std::move(layout);
  out.scale = plan.scale;
  return out;
}

ImportOutcome ImportRplanFile(const std::string& path, const std::string& name, const RplanOptions& options) {
  return ImportRplan(ReadFile(path), name, path, options);
}

}  // namespace zsn::scenes
