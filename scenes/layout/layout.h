// The house layout: the one description of a house that every importer and the
// generator produce, the furnisher fills and the exporter turns into meshes.
// Metres, a right-handed plan frame: x east, y north, z up; yaw about +z from +x.
// The JSON form is documented in docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/taxonomy.h"

namespace zsn::scenes {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Polygon = std::vector<Vec2>;  // simple, counter-clockwise, not closed

struct Room {
  int id = 0;
  api::RoomType type = api::RoomType::kOther;
  std::string source_label;  // the label in the source data ("restroom", "3")
  Polygon polygon;           // the floor area inside the walls
};

struct Wall {
  int id = 0;
  Vec2 a = Vec2::Zero();  // centre line end points
  Vec2 b = Vec2::Zero();
  double thickness = 0.1;
  bool exterior = false;  // on the outer shell of the house
};

// An opening in a wall. A door is walkable; a window is not.
struct Opening {
  int id = 0;
  Vec2 a = Vec2::Zero();  // end points on the wall's centre line
  Vec2 b = Vec2::Zero();
  int wall = -1;               // the wall it cuts, -1 if unknown
  std::vector<int> rooms;      // the rooms on either side (one for an exterior door)
  bool exterior = false;       // leads outside
  double sill = 0.0;           // bottom height (0 for doors)
  double height = 2.1;         // opening height
  double width() const { return (b - a).norm(); }
};

enum class Placement { kWall, kCorner, kMiddle, kOnWall, kOnTop };
std::string_view PlacementName(Placement p);
std::optional<Placement> PlacementFromName(std::string_view name);

struct ObjectInstance {
  int id = 0;  // the instance id, unique in the house, > 0 (0 = background)
  api::ObjectCategory category = api::ObjectCategory::kFurniture;
  std::string asset;       // finer kind for mesh and size choice ("Desk", "washing_basin")
  int room = -1;           // the room it stands in
  Vec3 position = Vec3::Zero();  // centre of the bottom face
  double yaw = 0.0;        // radians: its local x (width) axis is the plan x axis turned by yaw; its front faces local +y
  Vec3 size = Vec3::Ones();  // extent along its own x (width), y (depth), z (height)
  Placement placement = Placement::kMiddle;
  std::string mesh;        // "box", or "sh3f:<library>:<model id>"
};

struct Layout {
  std::string name;        // unique name in a dataset
  std::string source;      // "r2v", "rplan", "procgen", ...
  std::string source_id;   // the plan file or seed it came from
  double wall_height = 2.6;
  std::vector<Room> rooms;
  std::vector<Wall> walls;
  std::vector<Opening> doors;
  std::vector<Opening> windows;
  int exterior_door = -1;  // index into doors, -1 if none
  std::vector<ObjectInstance> objects;
};

// Geometry helpers on the plan.
double SignedArea(const Polygon& polygon);  // > 0 for counter-clockwise
double Area(const Polygon& polygon);
bool Contains(const Polygon& polygon, const Vec2& point);
Vec2 Centroid(const Polygon& polygon);
// The four corners of an object's footprint, counter-clockwise.
Polygon Footprint(const ObjectInstance& object);
// Axis-aligned bounds of every room polygon and wall end: min, max.
std::pair<Vec2, Vec2> Bounds(const Layout& layout);
double FloorArea(const Layout& layout);

// Removes the rooms with these ids, with the doors and windows that touch only
// them and the objects standing in them, and renumbers room ids 0..n-1 (room ids
// in doors, windows and objects follow; exterior_door follows or becomes -1).
void RemoveRooms(Layout& layout, const std::vector<int>& room_ids);

// Room index by id, -1 if none.
int RoomIndex(const Layout& layout, int room_id);

// Fits a door to the rooms it joins, for importers whose sources place doors
// better than they measure them. `fits(p)` says whether the door's line at
// point p runs between the rooms it joins (the right room, or the outside, on
// each side, wall face to wall face). Of the stretches of the line within
// min_width of the door where it fits (1 cm samples), the one overlapping the
// door most is its stretch. When the stretch is longer than the door, a door
// reaching past it (drawn into a corner) is moved into it, keeping its width,
// and one narrower than `min_width` is widened about its middle towards
// min_width, within the stretch (its ends found to a millimetre). A door never
// gets narrower. Returns whether the door changed.
bool FitDoor(Opening& door, double min_width, const std::function<bool(const Vec2&)>& fits);

}  // namespace zsn::scenes
