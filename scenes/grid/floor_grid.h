// A 2D raster of a layout on the floor plane: which room each cell lies in,
// where walls and furniture stand, and where a disc robot of a given radius can
// be. Used to check that rooms are reachable, to measure geodesic distances in
// generated houses, and to draw top-down pictures. The simulator builds its own
// grid from the scene geometry; this one is read straight off the layout.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "scenes/layout/layout.h"
#include "core/grid_search.h"

namespace zsn::scenes {

struct GridSpec {
  Vec2 origin = Vec2::Zero();  // corner of cell (0, 0)
  double cell = 0.05;          // metres per cell
  int cols = 0;                // along x
  int rows = 0;                // along y
  Vec2 Center(int col, int row) const {
    return origin + Vec2((col + 0.5) * cell, (row + 0.5) * cell);
  }
  cv::Point ToCell(const Vec2& p) const {
    return cv::Point(static_cast<int>(std::floor((p.x() - origin.x()) / cell)),
                     static_cast<int>(std::floor((p.y() - origin.y()) / cell)));
  }
  bool InBounds(const cv::Point& c) const {
    return c.x >= 0 && c.y >= 0 && c.x < cols && c.y < rows;
  }
};

struct RasterOptions {
  double cell = 0.05;
  double margin = 0.5;          // extra border around the house, metres
  bool furniture = true;        // floor-standing objects block cells
};

class FloorGrid {
 public:
  static FloorGrid Rasterize(const Layout& layout, const RasterOptions& options = {});

  const GridSpec& spec() const { return spec_; }
  // CV_32S: index into layout.rooms, -1 outside every room.
  const cv::Mat& room() const { return room_; }
  // CV_8U: 255 where a point can stand (room floor or door, no wall, no furniture).
  const cv::Mat& free() const { return free_; }
  // CV_8U: 255 on wall cells (door openings cut out).
  const cv::Mat& wall() const { return wall_; }
  // CV_8U: 255 where a disc of `radius` metres centred on the cell touches no
  // blocked cell.
  cv::Mat Navigable(double radius) const;

 private:
  GridSpec spec_;
  cv::Mat room_;
  cv::Mat free_;
  cv::Mat wall_;
};

// Shortest 8-connected path lengths in metres (core/grid_search.h: the one
// Dijkstra of zsonbench).
using api::GeodesicDistances;

struct Reachability {
  std::vector<int> unreachable_rooms;  // room ids with no navigable cell joined to the main part
  int navigable_cells = 0;
  int main_component_cells = 0;
};

// Main part = the connected navigable region holding the most cells.
Reachability CheckReachability(const Layout& layout, const FloorGrid& grid, double radius);

// Rooms not joined through doors to the front door's room (or, in a house
// without one, to the largest room).
std::vector<int> RoomsUnreachableThroughDoors(const Layout& layout);

}  // namespace zsn::scenes
