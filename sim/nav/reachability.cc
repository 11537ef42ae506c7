#include "sim/nav/reachability.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace zsn::sim {
namespace {

constexpr int kShift = 4;

cv::Point Sub(const scenes::GridSpec& g, const scenes::Vec2& p) {
  return cv::Point(static_cast<int>(std::lround(((p.x() - g.origin.x()) / g.cell - 0.5) * (1 << kShift))),
                   static_cast<int>(std::lround(((p.y() - g.origin.y()) / g.cell - 0.5) * (1 << kShift))));
}

cv::Mat RoomMask(const scenes::GridSpec& g, const scenes::Room& room) {
  cv::Mat mask = cv::Mat::zeros(g.rows, g.cols, CV_8U);
  std::vector<cv::Point> poly;
  for (const scenes::Vec2& p : room.polygon) poly.push_back(Sub(g, p));
  if (poly.size() >= 3) {
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return mask;
}

// The navigable cell nearest a point just inside the front door, within its room.
bool FrontDoorSeed(const scenes::Layout& layout, const NavGrid& grid, cv::Point& seed) {
  if (layout.exterior_door < 0 || layout.exterior_door >= static_cast<int>(layout.doors.size())) return false;
  const scenes::Opening& d = layout.doors[layout.exterior_door];
  if (d.rooms.empty() || d.width() < 1e-6) return false;
  const int ri = scenes::RoomIndex(layout, d.rooms.front());
  if (ri < 0) return false;
  const scenes::Room& room = layout.rooms[ri];
  const scenes::Vec2 m = 0.5 * (d.a + d.b);
  const scenes::Vec2 dir = (d.b - d.a) / d.width();
  scenes::Vec2 n(-dir.y(), dir.x());
  double thickness = 0.12;
  if (d.wall >= 0 && d.wall < static_cast<int>(layout.walls.size())) thickness = layout.walls[d.wall].thickness;
  const double step = 0.5 * thickness + grid.config().robot_radius + 0.05;
  if (!scenes::Contains(room.polygon, m + step * n)) n = -n;
  const scenes::Vec2 inside = m + step * n;
  const cv::Mat mask = RoomMask(grid.spec(), room) & grid.navigable();
  // Nearest navigable cell of the room within half the door's width plus a metre.
  const scenes::GridSpec& g = grid.spec();
  const double reach = 0.5 * d.width() + 1.0;
  double best = reach;
  bool found = false;
  const cv::Point c = g.ToCell(inside);
  const int r = static_cast<int>(std::ceil(reach / g.cell));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const cv::Point q(c.x + dx, c.y + dy);
      if (!g.InBounds(q) || !mask.at<uint8_t>(q)) continue;
      const double dist = (g.Center(q.x, q.y) - inside).norm();
      if (dist < best) {
        best = dist;
        seed = q;
        found = true;
      }
    }
  }
  return found;
}

// Without a front door: a cell of the largest navigable region of the largest room.
bool LargestRoomSeed(const scenes::Layout& layout, const NavGrid& grid, cv::Point& seed) {
  int largest = -1;
  for (size_t i = 0; i < layout.rooms.size(); ++i) {
    if (largest < 0 || scenes::Area(layout.rooms[i].polygon) > scenes::Area(layout.rooms[largest].polygon)) {
      largest = static_cast<int>(i);
    }
  }
  if (largest < 0) return false;
  cv::Mat labels;
  const int n = cv::connectedComponents(grid.navigable(), labels, 8, CV_32S);
  const cv::Mat room = RoomMask(grid.spec(), layout.rooms[largest]);
  std::vector<int> count(n, 0);
  std::vector<cv::Point> first(n);
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0 || !room.at<uint8_t>(y, x)) continue;
      if (count[l]++ == 0) first[l] = cv::Point(x, y);
    }
  }
  const int best = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
  if (count[best] == 0) return false;
  seed = first[best];
  return true;
}

std::string Names(const scenes::Layout& layout, const std::vector<int>& ids) {
  std::string out;
  for (int id : ids) {
    const int i = scenes::RoomIndex(layout, id);
    out += (out.empty() ? "" : " ") + std::string(i >= 0 ? api::RoomTypeName(layout.rooms[i].type) : "room") + "#" +
           std::to_string(id);
  }
  return out;
}

}  // namespace

std::vector<int> HouseReach::CutOff() const {
  std::vector<int> out;
  for (const RoomReach& r : rooms) {
    if (r.navigable > 0 && r.reachable == 0) out.push_back(r.room);
  }
  return out;
}

std::vector<int> HouseReach::NoNavigableFloor() const {
  std::vector<int> out;
  for (const RoomReach& r : rooms) {
    if (r.navigable == 0) out.push_back(r.room);
  }
  return out;
}

std::string HouseReach::Reason(const scenes::Layout& layout) const {
  if (!seeded) {
    return front_door ? "front door blocked (no navigable cell just inside it)" : "no front door and no navigable floor";
  }
  std::string out;
  const std::vector<int> cut = CutOff(), none = NoNavigableFloor();
  if (!cut.empty()) out = "unreachable rooms (geometry): " + Names(layout, cut);
  if (!none.empty()) out += (out.empty() ? "" : "; ") + std::string("rooms too narrow for the robot: ") + Names(layout, none);
  return out;
}

HouseReach CheckReach(const scenes::Layout& layout, const NavGrid& grid) {
  HouseReach out;
  cv::Mat& reached = out.reached;
  reached = cv::Mat::zeros(grid.spec().rows, grid.spec().cols, CV_8U);
  cv::Point& seed = out.seed;
  out.front_door = layout.exterior_door >= 0;
  out.seeded = out.front_door ? FrontDoorSeed(layout, grid, seed) : LargestRoomSeed(layout, grid, seed);
  if (out.seeded) {
    // 8-connected, as the geodesic fields are.
    cv::Mat nav = grid.navigable().clone();
    cv::Mat fill = cv::Mat::zeros(nav.rows + 2, nav.cols + 2, CV_8U);
    cv::floodFill(nav, fill, seed, cv::Scalar(255), nullptr, cv::Scalar(0), cv::Scalar(0),
                  8 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
    reached = fill(cv::Rect(1, 1, nav.cols, nav.rows)).clone();
  }
  for (const scenes::Room& room : layout.rooms) {
    const cv::Mat mask = RoomMask(grid.spec(), room) & grid.navigable();
    RoomReach r;
    r.room = room.id;
    r.type = room.type;
    r.navigable = cv::countNonZero(mask);
    r.reachable = out.seeded ? cv::countNonZero(mask & reached) : 0;
    out.rooms.push_back(r);
  }
  return out;
}

cv::Mat DrawReach(const NavGrid& grid, const HouseReach& reach) {
  cv::Mat out(grid.spec().rows, grid.spec().cols, CV_8UC3, cv::Scalar(255, 255, 255));
  out.setTo(cv::Scalar(200, 200, 200), grid.floor());
  out.setTo(cv::Scalar(0, 0, 255), grid.navigable());
  if (!reach.reached.empty()) out.setTo(cv::Scalar(60, 180, 60), reach.reached);
  out.setTo(cv::Scalar(0, 0, 0), grid.obstacle());
  if (reach.seeded) cv::circle(out, reach.seed, 3, cv::Scalar(255, 0, 0), cv::FILLED);
  cv::Mat flipped;
  cv::flip(out, flipped, 0);  // row 0 is the south edge of the grid
  return flipped;
}

HouseReach CheckReach(const scenes::Layout& layout, const scenes::HouseMesh& mesh, const NavConfig& config) {
  scenes::Layout bare = layout;
  bare.objects.clear();  // the mesh still holds them; only their view points are skipped
  return CheckReach(layout, NavGrid::Build(bare, mesh, config));
}

std::string ReachProblem(const scenes::Layout& layout, const scenes::HouseMesh& mesh, const NavConfig& config) {
  scenes::Layout bare = layout;
  bare.objects.clear();
  const bool furnished = !layout.objects.empty();
  if (furnished) {
    scenes::HouseMeshOptions options;
    options.ceilings = false;
    const HouseReach structure = CheckReach(bare, scenes::BuildHouseMesh(bare, options), config);
    if (!structure.ok()) return structure.Reason(layout);
  }
  const HouseReach reach = CheckReach(layout, mesh, config);
  if (!furnished) return reach.ok() ? "" : reach.Reason(layout);
  // Furnished: a room its own furniture fills (a WC and its toilet), or
  // leaves only a pocket of floor behind a fixture, is seen from its door; a
  // room with at least min_cut_off_floor of floor the robot cannot get to is
  // closed.
  if (!reach.seeded) return "furniture closes the way: " + reach.Reason(layout);
  const double cell_area = config.cell * config.cell;
  std::vector<int> closed;
  for (const RoomReach& r : reach.rooms) {
    if (r.reachable == 0 && r.navigable * cell_area >= kMinCutOffFloor) closed.push_back(r.room);
  }
  if (!closed.empty()) return "furniture closes the way: unreachable rooms: " + Names(layout, closed);
  return "";
}

}  // namespace zsn::sim
