// Room-type grids of floor plans: the data the floor-plan diffusion model is
// trained on and inpaints. A square grid of fixed metric cells; each cell holds
// one class: a canonical room type (api::RoomType ids 0..14), wall, door or
// outside, like RPLAN's component classes. docs/diffusion.md gives the choice
// of cell and grid size.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/taxonomy.h"

namespace zsn::agent::diffusion {

inline constexpr int kNumRooms = api::kNumRoomTypes;  // classes 0..kNumRooms-1
inline constexpr int kWall = kNumRooms;
inline constexpr int kDoor = kNumRooms + 1;
inline constexpr int kOutside = kNumRooms + 2;
inline constexpr int kNumClasses = kNumRooms + 3;
inline constexpr int kGridSize = 64;      // cells per side
inline constexpr double kCellSize = 0.25;  // metres per cell: 16 m x 16 m
inline constexpr uint8_t kUnknown = 255;   // an unobserved cell in an observation

inline bool IsRoom(int c) { return c >= 0 && c < kNumRooms; }
std::string ClassName(int c);  // "bedroom", ..., "wall", "door", "outside"

struct PlanGrid {
  int size = 0;                // cells per side
  double cell = kCellSize;     // metres
  std::vector<uint8_t> cells;  // row-major, row 0 = north (top of a picture), classes or kUnknown
  std::string name;            // the plan it came from

  PlanGrid() = default;
  PlanGrid(int n, uint8_t fill, double cell_size = kCellSize)
      : size(n), cell(cell_size), cells(static_cast<size_t>(n) * n, fill) {}
  uint8_t at(int row, int col) const { return cells[static_cast<size_t>(row) * size + col]; }
  uint8_t& at(int row, int col) { return cells[static_cast<size_t>(row) * size + col]; }
  bool InBounds(int row, int col) const { return row >= 0 && col >= 0 && row < size && col < size; }
  int Count(int c) const;
  int HouseCells() const;  // cells that are not outside (nor unknown)
};

// The eight rotations and flips of a square grid (k = 0..7, 0 = identity).
PlanGrid Dihedral(const PlanGrid& grid, int k);

// Throws FormatError naming `what` if the grid is not square `size` with valid classes.
void CheckGrid(const PlanGrid& grid, int size, bool allow_unknown, const std::string& what);

}  // namespace zsn::agent::diffusion
