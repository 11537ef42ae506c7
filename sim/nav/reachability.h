// The geometric check of a built house: from the navigable cells of the scene's
// own geometry (NavGrid, a disc robot of 0.18 m), which rooms can be reached
// from the front door. The layout's door graph says what the plan meant; this
// says what the mesh lets the robot do (a door drawn into a wall that another,
// overlapping wall still closes is open in the graph and shut here).
// `scenes import` and `scenes build` reject houses with a room this check finds
// cut off, naming the rooms.
#pragma once

#include <string>
#include <vector>

#include "scenes/layout/layout.h"
#include "scenes/mesh/house_mesh.h"
#include "sim/nav/nav_grid.h"

namespace zsn::sim {

struct RoomReach {
  int room = -1;               // room id
  api::RoomType type = api::RoomType::kOther;
  int navigable = 0;           // navigable cells inside the room's polygon
  int reachable = 0;           // of those, reachable from the front door
  bool ok() const { return reachable > 0; }
};

struct HouseReach {
  // Where the search starts: a navigable cell just inside the front door; a
  // house without one (an upper floor of a multi-storey plan) is searched from
  // the largest navigable region of its largest room.
  bool front_door = false;     // the house has a front door
  bool seeded = false;         // a start cell was found
  std::vector<RoomReach> rooms;  // in layout order
  cv::Mat reached;             // CV_8U 255: navigable cells reachable from the front door
  cv::Point seed{-1, -1};      // the start cell
  // Rooms with navigable floor that the robot cannot reach from the front door.
  std::vector<int> CutOff() const;
  // Rooms whose floor holds no cell the robot's centre may occupy (narrower
  // than its diameter everywhere, or filled with furniture).
  std::vector<int> NoNavigableFloor() const;
  bool ok() const { return seeded && CutOff().empty() && NoNavigableFloor().empty(); }
  // Why not ok, naming the rooms ("unreachable rooms (geometry): bedroom#3 ..."); empty when ok.
  std::string Reason(const scenes::Layout& layout) const;
};

HouseReach CheckReach(const scenes::Layout& layout, const NavGrid& grid);
// A picture of the check (BGR, one pixel a cell, north up): floor grey,
// obstacles black, reachable cells green, navigable cells cut off red, the
// start cell blue.
cv::Mat DrawReach(const NavGrid& grid, const HouseReach& reach);
// Builds the navigable grid of `mesh` (object view points are not computed).
HouseReach CheckReach(const scenes::Layout& layout, const scenes::HouseMesh& mesh, const NavConfig& config = {});

// The check as `scenes import` / `scenes build` apply it: empty when the house
// passes, else the reason to reject it. The bare structure (walls, doors, no
// furniture) must let the robot reach the floor of every room; with furniture,
// no room may keep kMinCutOffFloor or more of navigable floor the robot cannot
// get to ("furniture closes the way"). A room its furniture fills (a WC and
// its toilet) or leaves only a smaller pocket of is allowed: it is seen from
// its door.
constexpr double kMinCutOffFloor = 1.0;  // m²
std::string ReachProblem(const scenes::Layout& layout, const scenes::HouseMesh& mesh, const NavConfig& config = {});

}  // namespace zsn::sim
