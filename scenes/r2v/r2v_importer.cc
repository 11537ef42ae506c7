#include "scenes/r2v/r2v_importer.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "scenes/grid/floor_grid.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::scenes {
namespace {

bool IsRoomLabel(const std::string& c) {
  return c == "PS" || api::RoomTypeFromR2vLabel(c).has_value();
}

struct Seed {
  std::string label;
  cv::Point cell;
  bool solid = false;  // a pipe shaft: its cells become wall
};

// The raster frame: metres, y north, cell (0, 0) at `origin`.
struct Frame {
  double scale = 0.0;  // metres per pixel
  double min_x = 0.0;
  double max_y = 0.0;
  GridSpec grid;
  Vec2 ToMetres(double px, double py) const { return Vec2((px - min_x) * scale, (max_y - py) * scale); }
};

cv::Point SubCell(const GridSpec& g, const Vec2& p) {
  constexpr double k = 16.0;
  return cv::Point(static_cast<int>(std::lround(((p.x() - g.origin.x()) / g.cell - 0.5) * k)),
                   static_cast<int>(std::lround(((p.y() - g.origin.y()) / g.cell - 0.5) * k)));
}

std::string Describe(const std::vector<int>& ids, const Layout& layout) {
  std::ostringstream out;
  for (size_t i = 0; i < ids.size(); ++i) {
    const int idx = RoomIndex(layout, ids[i]);
    out << (i ? " " : "") << (idx >= 0 ? layout.rooms[idx].source_label : "?") << "#" << ids[i];
  }
  return out.str();
}

ImportOutcome Reject(std::string reason) {
  ImportOutcome out;
  out.reason = std::move(reason);
  return out;
}

// One plan on its way in: its elements by kind, the raster its rooms are
// recovered from, and the layout built from them, filled stage by stage.
struct R2vImport {
  explicit R2vImport(const R2vOptions& options) : opt(options) {}

  const R2vOptions& opt;
  std::vector<const R2vElement*> walls, doors, labels, fixtures;
  Frame f;
  int thick = 0;          // drawn wall thickness, cells
  cv::Mat open;           // CV_8U: 255 where no wall is drawn
  cv::Mat component;      // CV_32S: 4-connected region of each open cell
  int num_components = 0;
  std::vector<bool> outside;  // per region: reaches the raster's border
  std::vector<Seed> seeds;
  cv::Mat owner;          // CV_32S: the seed whose region holds the cell, -1 none
  cv::Mat drawing;        // CV_8U: 255 on the kept floor's drawing
  std::vector<int> room_of_seed;
  Layout layout;
  int dropped_rooms = 0;
  int added_doors = 0;

  // The room whose region holds cell `c`, or -1 (a wall, the outside, a solid part).
  int RoomAt(const cv::Point& c) const {
    const GridSpec& g = f.grid;
    if (!g.InBounds(c)) return -1;
    const int o = owner.at<int>(c);
    return o >= 0 ? room_of_seed[o] : -1;
  }
  // Whether cell `c` lies outside the house (off the raster counts as outside).
  bool IsOutside(const cv::Point& c) const {
    const GridSpec& g = f.grid;
    return !g.InBounds(c) || (open.at<uint8_t>(c) && outside[component.at<int>(c)]);
  }
};

// Sorts the plan's elements into walls, doors, room labels and fixtures; other
// categories (windows, stairs, ...) are left out.
void SortElements(const std::vector<R2vElement>& elements, R2vImport& plan) {
  for (const R2vElement& e : elements) {
    if (e.category == "wall") plan.walls.push_back(&e);
    else if (e.category == "door") plan.doors.push_back(&e);
    else if (IsRoomLabel(e.category)) plan.labels.push_back(&e);
    else if (api::ObjectFromR2vFixture(e.category)) plan.fixtures.push_back(&e);
  }
}

// The plan's metres per pixel, from the sizes of its doors and fixtures; none
// when no door or fixture has a size.
std::optional<double> EstimateScale(const R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  // Scale: the median of per-element estimates, each door taken as door_width
  // and each fixture as its typical size (the data set's median size relative
  // to the plan's median door, times door_width), so one odd door cannot skew it.
  std::vector<double> estimates;
  for (const R2vElement* d : plan.doors) {
    const double len = std::hypot(d->x2 - d->x1, d->y2 - d->y1);
    if (len > 0) estimates.push_back(opt.door_width / len);
  }
  for (const R2vElement* e : plan.fixtures) {
    const double len = std::max(std::abs(e->x2 - e->x1), std::abs(e->y2 - e->y1));
    double ratio = 0.0;  // fixture long side / median door, over all plans
    if (e->category == "toilet") ratio = 0.90;
    if (e->category == "bathtub") ratio = 1.47;
    if (e->category == "washing_basin") ratio = 0.75;
    if (e->category == "cooking_counter") ratio = 1.86;
    if (ratio > 0 && len > 0) estimates.push_back(ratio * opt.door_width / len);
  }
  if (estimates.empty()) return std::nullopt;
  std::nth_element(estimates.begin(), estimates.begin() + estimates.size() / 2, estimates.end());
  return estimates[estimates.size() / 2];
}

// Places the raster over the whole drawing at `scale`, with a metre of margin;
// false when the plan is too large to raster (over 200 m across).
bool FitFrame(const std::vector<R2vElement>& elements, double scale, R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  Frame& f = plan.f;
  f.scale = scale;
  double min_x = 1e18, max_x = -1e18, min_y = 1e18, max_y = -1e18;
  for (const R2vElement& e : elements) {
    min_x = std::min({min_x, e.x1, e.x2});
    max_x = std::max({max_x, e.x1, e.x2});
    min_y = std::min({min_y, e.y1, e.y2});
    max_y = std::max({max_y, e.y1, e.y2});
  }
  f.min_x = min_x;
  f.max_y = max_y;
  const double margin = 1.0;
  f.grid.cell = opt.cell;
  f.grid.origin = Vec2(-margin, -margin);
  // Sized as doubles and checked before the cast (a far coordinate would overflow an int).
  const double cols = std::ceil(((max_x - min_x) * f.scale + 2 * margin) / opt.cell);
  const double rows = std::ceil(((max_y - min_y) * f.scale + 2 * margin) / opt.cell);
  if (!(cols <= 4000.0 && rows <= 4000.0)) return false;
  f.grid.cols = static_cast<int>(cols);
  f.grid.rows = static_cast<int>(rows);
  return true;
}

// Draws the walls into the raster and finds its open regions, marking those
// that reach the border (the outside of the house).
void RasterizeWalls(R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  const Frame& f = plan.f;
  const GridSpec& g = f.grid;
  // Wall raster.
  cv::Mat wall = cv::Mat::zeros(g.rows, g.cols, CV_8U);
  plan.thick = std::max(1, static_cast<int>(std::lround(opt.wall_thickness / opt.cell)));
  for (const R2vElement* w : plan.walls) {
    cv::line(wall, SubCell(g, f.ToMetres(w->x1, w->y1)), SubCell(g, f.ToMetres(w->x2, w->y2)),
             cv::Scalar(255), plan.thick, cv::LINE_8, 4);
  }
  plan.open = wall == 0;
  cv::Mat& component = plan.component;
  plan.num_components = cv::connectedComponents(plan.open, component, 4, CV_32S);
  std::vector<bool>& outside = plan.outside;
  outside.assign(plan.num_components, false);
  for (int x = 0; x < g.cols; ++x) {
    outside[component.at<int>(0, x)] = true;
    outside[component.at<int>(g.rows - 1, x)] = true;
  }
  for (int y = 0; y < g.rows; ++y) {
    outside[component.at<int>(y, 0)] = true;
    outside[component.at<int>(y, g.cols - 1)] = true;
  }
}

// Seeds a room at each label inside closed walls; returns why the plan is
// rejected (open walls, no room label inside), or "" when it is not.
std::string SeedLabeledRooms(R2vImport& plan) {
  const Frame& f = plan.f;
  const GridSpec& g = f.grid;
  const cv::Mat& open = plan.open;
  std::vector<Seed>& seeds = plan.seeds;
  // Seeds: the open cell nearest each label box's centre, inside the box.
  for (const R2vElement* l : plan.labels) {
    const Vec2 a = f.ToMetres(l->x1, l->y1);
    const Vec2 b = f.ToMetres(l->x2, l->y2);
    const cv::Point c = g.ToCell(0.5 * (a + b));
    const cv::Point lo = g.ToCell(a.cwiseMin(b));
    const cv::Point hi = g.ToCell(a.cwiseMax(b));
    cv::Point best(-1, -1);
    double best_d = 1e18;
    for (int y = std::max(0, lo.y); y <= std::min(g.rows - 1, hi.y); ++y) {
      for (int x = std::max(0, lo.x); x <= std::min(g.cols - 1, hi.x); ++x) {
        if (!open.at<uint8_t>(y, x)) continue;
        const double d = std::hypot(x - c.x, y - c.y);
        if (d < best_d) {
          best_d = d;
          best = cv::Point(x, y);
        }
      }
    }
    if (best.x < 0) continue;  // a label drawn over a wall: nothing to seed
    seeds.push_back({l->category, best, l->category == "PS"});
  }
  // Seeds outside the house: balconies left open are dropped; anything else
  // means the walls do not close.
  std::vector<Seed> inside;
  for (const Seed& s : seeds) {
    if (!plan.outside[plan.component.at<int>(s.cell)]) {
      inside.push_back(s);
    } else if (s.label != "balcony" && !s.solid) {
      return "open walls around " + s.label;
    }
  }
  seeds = inside;
  if (std::none_of(seeds.begin(), seeds.end(), [](const Seed& s) { return !s.solid; })) {
    return "no rooms (no label inside closed walls)";
  }
  return "";
}

// Seeds a room of type other in each large enclosed region that holds no label.
void SeedUnlabeledRooms(R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  const GridSpec& g = plan.f.grid;
  const int num_components = plan.num_components;
  const cv::Mat& component = plan.component;
  // Unlabelled enclosed regions: large ones become rooms of type other.
  std::vector<int> area(num_components, 0);
  std::vector<cv::Point> first_cell(num_components, cv::Point(-1, -1));
  for (int y = 0; y < g.rows; ++y) {
    for (int x = 0; x < g.cols; ++x) {
      const int c = component.at<int>(y, x);
      if (!plan.open.at<uint8_t>(y, x)) continue;
      if (area[c]++ == 0) first_cell[c] = cv::Point(x, y);
    }
  }
  std::vector<bool> seeded(num_components, false);
  for (const Seed& s : plan.seeds) seeded[component.at<int>(s.cell)] = true;
  const int min_cells = static_cast<int>(opt.min_unlabeled_room / (opt.cell * opt.cell));
  for (int c = 1; c < num_components; ++c) {
    if (plan.outside[c] || seeded[c] || area[c] < min_cells) continue;
    plan.seeds.push_back({"unlabeled", first_cell[c], false});
  }
}

// Gives each open cell to the seed nearest it through open cells, so that a
// region with several labels (an open living-dining-kitchen) is split between them.
void SplitRegionsBetweenSeeds(R2vImport& plan) {
  const GridSpec& g = plan.f.grid;
  const cv::Mat& open = plan.open;
  const std::vector<Seed>& seeds = plan.seeds;
  // Split each region between its seeds by breadth-first distance.
  cv::Mat& owner = plan.owner;
  owner = cv::Mat(g.rows, g.cols, CV_32S, cv::Scalar(-1));
  std::deque<cv::Point> queue;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (owner.at<int>(seeds[i].cell) >= 0) continue;
    owner.at<int>(seeds[i].cell) = static_cast<int>(i);
    queue.push_back(seeds[i].cell);
  }
  const cv::Point steps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!queue.empty()) {
    const cv::Point p = queue.front();
    queue.pop_front();
    for (const cv::Point& s : steps) {
      const cv::Point q = p + s;
      if (!g.InBounds(q) || !open.at<uint8_t>(q) || owner.at<int>(q) >= 0) continue;
      owner.at<int>(q) = owner.at<int>(p);
      queue.push_back(q);
    }
  }
}

// Marks the drawing of the floor with the most room cells; the other floors of
// a multi-storey plan are left out.
void KeepLargestDrawing(R2vImport& plan) {
  const GridSpec& g = plan.f.grid;
  const cv::Mat& open = plan.open;
  const cv::Mat& owner = plan.owner;
  cv::Mat& drawing = plan.drawing;
  // A multi-storey plan draws each floor apart: keep the largest drawing.
  cv::Mat house(g.rows, g.cols, CV_8U);
  for (int y = 0; y < g.rows; ++y) {
    for (int x = 0; x < g.cols; ++x) {
      const bool out = open.at<uint8_t>(y, x) && plan.outside[plan.component.at<int>(y, x)];
      house.at<uint8_t>(y, x) = out ? 0 : 255;
    }
  }
  const int n = cv::connectedComponents(house, drawing, 8, CV_32S);
  std::vector<int> floor_cells(n, 0);
  for (int y = 0; y < g.rows; ++y) {
    for (int x = 0; x < g.cols; ++x) {
      const int o = owner.at<int>(y, x);
      if (o >= 0 && !plan.seeds[o].solid) ++floor_cells[drawing.at<int>(y, x)];
    }
  }
  const int keep = static_cast<int>(std::max_element(floor_cells.begin(), floor_cells.end()) - floor_cells.begin());
  drawing = drawing == keep;
}

// Starts the layout and adds a room for each seed on the kept floor, its
// outline traced from the seed's region.
void TraceRooms(const std::string& name, const std::string& where, R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  const GridSpec& g = plan.f.grid;
  const std::vector<Seed>& seeds = plan.seeds;
  Layout& layout = plan.layout;
  // Rooms from the seeds' regions.
  layout.name = name;
  layout.source = "r2v";
  layout.source_id = where;
  layout.wall_height = opt.wall_height;
  plan.room_of_seed.assign(seeds.size(), -1);
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (seeds[i].solid) continue;
    if (!plan.drawing.at<uint8_t>(seeds[i].cell)) {
      ++plan.dropped_rooms;
      continue;
    }
    cv::Mat mask = plan.owner == static_cast<int>(i);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    if (contours.empty()) continue;
    const auto& largest = *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
      return cv::contourArea(a) < cv::contourArea(b);
    });
    std::vector<cv::Point> simple;
    cv::approxPolyDP(largest, simple, 1.0, true);
    if (simple.size() < 3) continue;
    Room room;
    room.id = static_cast<int>(layout.rooms.size());
    room.source_label = seeds[i].label;
    room.type = seeds[i].label == "unlabeled" ? api::RoomType::kOther : *api::RoomTypeFromR2vLabel(seeds[i].label);
    for (const cv::Point& p : simple) room.polygon.push_back(g.Center(p.x, p.y));
    if (SignedArea(room.polygon) < 0) std::reverse(room.polygon.begin(), room.polygon.end());
    if (Area(room.polygon) < 0.2) continue;
    plan.room_of_seed[i] = room.id;
    layout.rooms.push_back(std::move(room));
  }
}

// Adds the walls of the kept floor, each marked exterior where one side is
// outside the house.
void AddWalls(R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  const Frame& f = plan.f;
  const GridSpec& g = f.grid;
  Layout& layout = plan.layout;
  // Walls, exterior where one side is outside.
  for (const R2vElement* w : plan.walls) {
    Wall wall_out;
    wall_out.id = static_cast<int>(layout.walls.size());
    wall_out.a = f.ToMetres(w->x1, w->y1);
    wall_out.b = f.ToMetres(w->x2, w->y2);
    wall_out.thickness = opt.wall_thickness;
    if ((wall_out.b - wall_out.a).norm() < 1e-6) continue;
    const cv::Point mid_cell = g.ToCell(0.5 * (wall_out.a + wall_out.b));
    if (g.InBounds(mid_cell) && !plan.drawing.at<uint8_t>(mid_cell)) continue;  // another floor
    const Vec2 d = (wall_out.b - wall_out.a).normalized();
    const Vec2 n(-d.y(), d.x());
    const Vec2 m = 0.5 * (wall_out.a + wall_out.b);
    const double off = 0.5 * opt.wall_thickness + 1.5 * opt.cell;
    wall_out.exterior = plan.IsOutside(g.ToCell(m + off * n)) || plan.IsOutside(g.ToCell(m - off * n));
    layout.walls.push_back(wall_out);
  }
}

// Adds the drawn doors, each joining the rooms found on either side of it (or
// a room and the outside), fitted to its wall and tied to the wall it lies on.
void AddDoors(R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  const Frame& f = plan.f;
  const GridSpec& g = f.grid;
  Layout& layout = plan.layout;
  // Doors: the rooms on either side.
  for (const R2vElement* d : plan.doors) {
    Opening o;
    o.a = f.ToMetres(d->x1, d->y1);
    o.b = f.ToMetres(d->x2, d->y2);
    if (o.width() < 1e-6) continue;
    const Vec2 dir = (o.b - o.a).normalized();
    const Vec2 n(-dir.y(), dir.x());
    const Vec2 m = 0.5 * (o.a + o.b);
    int side[2] = {-1, -1};
    bool out_side[2] = {false, false};
    for (int k = 0; k < 2; ++k) {
      const double sign = k ? -1.0 : 1.0;
      for (double off : {0.5 * opt.wall_thickness + 1.5 * opt.cell, 0.25, 0.4}) {
        const cv::Point c = g.ToCell(m + sign * off * n);
        if (side[k] < 0) side[k] = plan.RoomAt(c);
        if (side[k] < 0 && plan.IsOutside(c)) out_side[k] = true;
        if (side[k] >= 0) {
          out_side[k] = false;
          break;
        }
      }
    }
    if (side[0] >= 0 && side[1] >= 0 && side[0] != side[1]) {
      o.rooms = {side[0], side[1]};
    } else if (side[0] >= 0 && out_side[1]) {
      o.rooms = {side[0]};
      o.exterior = true;
    } else if (side[1] >= 0 && out_side[0]) {
      o.rooms = {side[1]};
      o.exterior = true;
    } else {
      continue;  // a door between a room and itself or into a solid part
    }
    // A door is fitted to the stretch of its line where the same rooms (or the
    // outside) lie on both sides: moved out of a corner, widened to min_door_width.
    const int want[2] = {side[0], side[1]};
    FitDoor(o, opt.min_door_width, [&](const Vec2& p) {
      for (int k = 0; k < 2; ++k) {
        const cv::Point c = g.ToCell(p + (k ? -1.0 : 1.0) * (0.5 * opt.wall_thickness + 1.5 * opt.cell) * n);
        if (want[k] >= 0 ? plan.RoomAt(c) != want[k] : !plan.IsOutside(c)) return false;
      }
      return true;
    });
    // The wall it lies on.
    for (const Wall& w : layout.walls) {
      const Vec2 wd = (w.b - w.a).normalized();
      if (std::abs(wd.dot(dir)) < 0.99) continue;
      const double t = (m - w.a).dot(wd);
      const double dist = std::abs((m - w.a).dot(Vec2(-wd.y(), wd.x())));
      if (dist < 0.06 && t > -0.05 && t < (w.b - w.a).norm() + 0.05) {
        o.wall = w.id;
        break;
      }
    }
    o.id = static_cast<int>(layout.doors.size());
    o.height = std::min(2.1, opt.wall_height - 0.1);
    layout.doors.push_back(o);
  }
}

// Adds a full-height opening wherever two rooms' regions touch along 30 cm or
// more without a wall between them (an open plan).
void AddOpenPlanOpenings(R2vImport& plan) {
  const GridSpec& g = plan.f.grid;
  Layout& layout = plan.layout;
  // Openings where two rooms' regions touch without a wall (an open plan).
  std::map<std::pair<int, int>, std::vector<Vec2>> touching;
  for (int y = 0; y + 1 < g.rows; ++y) {
    for (int x = 0; x + 1 < g.cols; ++x) {
      const int a = plan.RoomAt({x, y});
      if (a < 0) continue;
      for (const cv::Point& q : {cv::Point(x + 1, y), cv::Point(x, y + 1)}) {
        const int b = plan.RoomAt(q);
        if (b < 0 || b == a) continue;
        const Vec2 mid = 0.5 * (g.Center(x, y) + g.Center(q.x, q.y));
        touching[{std::min(a, b), std::max(a, b)}].push_back(mid);
      }
    }
  }
  for (const auto& [pair, points] : touching) {
    if (points.size() < 6) continue;  // under 30 cm of contact
    Vec2 lo = points[0], hi = points[0];
    for (const Vec2& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    Opening o;
    o.id = static_cast<int>(layout.doors.size());
    const bool along_x = (hi.x() - lo.x()) >= (hi.y() - lo.y());
    const Vec2 mid = 0.5 * (lo + hi);
    o.a = along_x ? Vec2(lo.x(), mid.y()) : Vec2(mid.x(), lo.y());
    o.b = along_x ? Vec2(hi.x(), mid.y()) : Vec2(mid.x(), hi.y());
    o.rooms = {pair.first, pair.second};
    o.height = plan.opt.wall_height;
    layout.doors.push_back(o);
  }
}

// Picks the house's front door among its exterior doors.
void ChooseFrontDoor(Layout& layout) {
  // The front door: an exterior door of the entryway if there is one.
  for (size_t i = 0; i < layout.doors.size(); ++i) {
    const Opening& o = layout.doors[i];
    if (!o.exterior) continue;
    const bool entry = layout.rooms[RoomIndex(layout, o.rooms[0])].type == api::RoomType::kEntryway;
    if (layout.exterior_door < 0 || entry) layout.exterior_door = static_cast<int>(i);
    if (entry) break;
  }
  // An upper floor has no front door of its own: exterior_door stays -1.
}

// Where two rooms face each other across one wall: for each pair of rooms and
// direction across the wall, the midpoints between their facing cells.
std::map<std::tuple<int, int, int>, std::vector<Vec2>> ContactsAcrossWalls(const R2vImport& plan) {
  const GridSpec& g = plan.f.grid;
  const int reach = plan.thick + 3;
  // Contacts across one wall: pair of rooms -> midpoints, per wall direction.
  std::map<std::tuple<int, int, int>, std::vector<Vec2>> contacts;
  for (int y = 0; y < g.rows; ++y) {
    for (int x = 0; x < g.cols; ++x) {
      const int a = plan.RoomAt({x, y});
      if (a < 0) continue;
      for (int dir = 0; dir < 2; ++dir) {
        const cv::Point step = dir == 0 ? cv::Point(1, 0) : cv::Point(0, 1);
        cv::Point q(x, y);
        bool crossed = false;
        for (int k = 1; k <= reach; ++k) {
          q += step;
          if (!g.InBounds(q)) break;
          if (!plan.open.at<uint8_t>(q)) {
            crossed = true;
            continue;
          }
          const int b = plan.RoomAt(q);
          if (crossed && b >= 0 && b != a) {
            const Vec2 mid = 0.5 * (g.Center(x, y) + g.Center(q.x, q.y));
            contacts[{std::min(a, b), std::max(a, b), dir}].push_back(mid);
          }
          break;
        }
      }
    }
  }
  return contacts;
}

// Rooms cut off from the front door (built-in closets and balconies, whose
// sliding doors R2V draws as wall, and rooms whose door was not annotated) get
// a door in the middle of the longest wall they share with a reachable room,
// one at a time until all are reachable or none shares 40 cm of wall.
void ConnectCutOffRooms(R2vImport& plan) {
  const R2vOptions& opt = plan.opt;
  Layout& layout = plan.layout;
  const std::map<std::tuple<int, int, int>, std::vector<Vec2>> contacts = ContactsAcrossWalls(plan);
  for (;;) {
    const std::vector<int> cut_off = RoomsUnreachableThroughDoors(layout);
    if (cut_off.empty()) break;
    auto is_cut = [&](int id) { return std::find(cut_off.begin(), cut_off.end(), id) != cut_off.end(); };
    const std::vector<Vec2>* best = nullptr;
    int best_dir = 0, from = -1, to = -1;
    for (const auto& [key, points] : contacts) {
      const auto [a, b, dir] = key;
      if (is_cut(a) == is_cut(b)) continue;
      if (!best || points.size() > best->size()) {
        best = &points;
        best_dir = dir;
        from = is_cut(a) ? a : b;
        to = is_cut(a) ? b : a;
      }
    }
    if (!best || best->size() < 8) break;  // nothing shares 40 cm of wall
    Vec2 lo = (*best)[0], hi = (*best)[0];
    for (const Vec2& p : *best) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // dir 0: rooms side by side along x, so the wall runs along y.
    const Vec2 mid = 0.5 * (lo + hi);
    const double span = best_dir == 0 ? hi.y() - lo.y() : hi.x() - lo.x();
    const api::RoomType t = layout.rooms[RoomIndex(layout, from)].type;
    const bool sliding = t == api::RoomType::kCloset || t == api::RoomType::kBalcony;
    const double width = std::min(span - 0.1, sliding ? 1.6 : opt.door_width);
    Opening o;
    o.id = static_cast<int>(layout.doors.size());
    o.a = best_dir == 0 ? Vec2(mid.x(), mid.y() - 0.5 * width) : Vec2(mid.x() - 0.5 * width, mid.y());
    o.b = best_dir == 0 ? Vec2(mid.x(), mid.y() + 0.5 * width) : Vec2(mid.x() + 0.5 * width, mid.y());
    o.rooms = {from, to};
    o.height = std::min(2.1, opt.wall_height - 0.1);
    layout.doors.push_back(o);
    ++plan.added_doors;
  }
}

// Adds the fixtures (toilet, bathtub, basin, counter) as wall-standing boxes in
// the rooms they are drawn in.
void AddFixtures(R2vImport& plan) {
  const Frame& f = plan.f;
  const GridSpec& g = f.grid;
  Layout& layout = plan.layout;
  // Fixtures as furniture.
  for (const R2vElement* e : plan.fixtures) {
    const Vec2 a = f.ToMetres(e->x1, e->y1);
    const Vec2 b = f.ToMetres(e->x2, e->y2);
    ObjectInstance o;
    o.id = static_cast<int>(layout.objects.size()) + 1;
    o.category = *api::ObjectFromR2vFixture(e->category);
    o.asset = e->category;
    const Vec2 c = 0.5 * (a + b);
    o.position = Vec3(c.x(), c.y(), 0.0);
    const Vec2 ext = (b - a).cwiseAbs().cwiseMax(Vec2(0.2, 0.2));
    double height = 0.8;
    switch (o.category) {
      case api::ObjectCategory::kToilet: height = 0.75; break;
      case api::ObjectCategory::kBathtub: height = 0.55; break;
      case api::ObjectCategory::kSink: height = 0.85; break;
      case api::ObjectCategory::kCounter: height = 0.9; break;
      default: break;
    }
    o.size = Vec3(ext.x(), ext.y(), height);
    o.placement = Placement::kWall;
    o.mesh = "box";
    o.room = plan.RoomAt(g.ToCell(c));
    if (o.room < 0) continue;  // drawn outside any room
    layout.objects.push_back(o);
  }
}

}  // namespace

std::vector<R2vElement> ParseR2v(const std::string& text, const std::string& where) {
  std::vector<R2vElement> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    R2vElement e;
    e.line = number;
    if (!(fields >> e.x1 >> e.y1 >> e.x2 >> e.y2 >> e.category)) {
      throw FormatError(where + ":" + std::to_string(number) +
                        ": expected 'x1 y1 x2 y2 category d1 d2', got '" + line + "'");
    }
    if (!std::isfinite(e.x1) || !std::isfinite(e.y1) || !std::isfinite(e.x2) || !std::isfinite(e.y2)) {
      throw FormatError(where + ":" + std::to_string(number) + ": non-finite coordinate");
    }
    out.push_back(e);
  }
  return out;
}

ImportOutcome ImportR2v(const std::string& text, const std::string& name, const std::string& where,
                        const R2vOptions& opt) {
  const std::vector<R2vElement> elements = ParseR2v(text, where);
  R2vImport plan(opt);
  SortElements(elements, plan);
  if (plan.walls.empty()) return Reject("no walls");
  if (plan.doors.empty()) return Reject("no doors (the scale comes from door widths)");
  if (plan.labels.empty()) return Reject("no rooms (no room labels)");
  const std::optional<double> scale = EstimateScale(plan);
  if (!scale) return Reject("degenerate doors");
  if (!FitFrame(elements, *scale, plan)) return Reject("plan larger than 200 m across");

  RasterizeWalls(plan);
  if (const std::string reason = SeedLabeledRooms(plan); !reason.empty()) return Reject(reason);
  SeedUnlabeledRooms(plan);
  SplitRegionsBetweenSeeds(plan);
  KeepLargestDrawing(plan);

  TraceRooms(name, where, plan);
  AddWalls(plan);
  AddDoors(plan);
  AddOpenPlanOpenings(plan);
  ChooseFrontDoor(plan.layout);
  ConnectCutOffRooms(plan);
  AddFixtures(plan);

  Layout& layout = plan.layout;
  if (FloorArea(layout) < opt.min_house_area) {
    return Reject("implausibly small house (" + std::to_string(FloorArea(layout)) + " m2 at the estimated scale)");
  }
  const std::vector<int> cut_off = RoomsUnreachableThroughDoors(layout);
  if (!cut_off.empty()) {
    ImportOutcome out = Reject("unreachable rooms: " + Describe(cut_off, layout));
    out.layout = std::move(layout);  // kept for pictures of what went wrong
    out.scale = plan.f.scale;
    return out;
  }

  ImportOutcome out;
  out.ok = true;
  out.layout = std::move(layout);
  out.scale = plan.f.scale;
  out.added_doors = plan.added_doors;
  out.dropped_rooms = plan.dropped_rooms;
  return out;
}

ImportOutcome ImportR2vFile(const std::string& path, const std::string& name, const R2vOptions& options) {
  return ImportR2v(ReadFile(path), name, path, options);
}

}  // namespace zsn::scenes
