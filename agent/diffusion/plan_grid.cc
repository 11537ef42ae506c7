#include "agent/diffusion/plan_grid.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace zsn::agent::diffusion {

std::string ClassName(int c) {
  if (IsRoom(c)) return std::string(api::RoomTypeName(static_cast<api::RoomType>(c)));
  if (c == kWall) return "wall";
  if (c == kDoor) return "door";
  if (c == kOutside) return "outside";
  if (c == kUnknown) return "unknown";
  return "class " + std::to_string(c);
}

int PlanGrid::Count(int c) const {
  return static_cast<int>(std::count(cells.begin(), cells.end(), static_cast<uint8_t>(c)));
}

int PlanGrid::HouseCells() const {
  int n = 0;
  for (uint8_t c : cells) n += c != kOutside && c != kUnknown;
  return n;
}


PlanGrid Dihedral(const PlanGrid& grid, int k) {
  if (k < 0 || k > 7) throw Error("Dihedral: k must be 0..7, got " + std::to_string(k));
  PlanGrid out = grid;
  const int n = grid.size;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      int rr = r, cc = c;
      if (k & 4) cc = n - 1 - cc;  // flip first
      for (int t = 0; t < (k & 3); ++t) {  // then quarter turns
        const int nr = cc, nc = n - 1 - rr;
        rr = nr;
        cc = nc;
      }
      out.at(rr, cc) = grid.at(r, c);
    }
  }
  return out;
}

void CheckGrid(const PlanGrid& grid, int size, bool allow_unknown, const std::string& what) {
  if (grid.size != size || grid.cells.size() != static_cast<size_t>(size) * size) {
    throw FormatError(what + ": grid is " + std::to_string(grid.size) + "x" + std::to_string(grid.size) + " (" +
                      std::to_string(grid.cells.size()) + " cells), expected " + std::to_string(size) + "x" +
                      std::to_string(size));
  }
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    const uint8_t c = grid.cells[i];
    if (c < kNumClasses || (allow_unknown && c == kUnknown)) continue;
    throw FormatError(what + ": cell " + std::to_string(i) + " holds class " + std::to_string(c));
  }
}

}  // namespace zsn::agent::diffusion
