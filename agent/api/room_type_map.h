// What an agent believes about room types, cell by cell, in the plan frame:
// the room-type layer of an Environmental Attributes Map, exported for the
// harness to score (SUC, EPP) and to draw. Header-only, no dependencies
// beyond the standard library and Eigen, so policies expose it without the
// harness linking the map.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace zsn::agent {

struct RoomTypeMap {
  int rows = 0, cols = 0;                         // row = y, col = x (as MapFrame)
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // plan point of cell (0, 0)'s corner
  double cell = 0.2;                              // m
  std::vector<int8_t> type;        // api::RoomType per cell, -1: no type believed
  // The seen cells' types from the observations alone, where `type` also
  // holds the inpainter's answer on seen cells (EamConfig::seen_prediction):
  // what the inpainter is shown (inpainter_input.h). Empty: the same as `type`.
  std::vector<int8_t> observed_type;
  std::vector<uint8_t> observed;   // 1: the agent has seen the cell
  std::vector<uint8_t> predicted;  // 1: not seen, its type predicted (diffusion)
  std::vector<float> confidence;   // of the cell's type, in [0, 1]
  std::vector<uint8_t> obstacle;   // 1: an obstacle on the occupancy map (walls, furniture)
  std::vector<uint8_t> tall;       // 1: a depth point at wall height was seen in the cell (inpainter_input.h); may be empty
  // For pictures: the most likely object category of a cell when at least
  // 50% likely (-1: none), and the frontiers last planned over with the room
  // type around them (-1: none known).
  std::vector<int8_t> object;
  struct FrontierMark {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    int room = -1;
    float confidence = 0.0f;
  };
  std::vector<FrontierMark> frontiers;

  size_t size() const { return static_cast<size_t>(rows) * cols; }
  Eigen::Vector2d Center(int row, int col) const { return origin + Eigen::Vector2d((col + 0.5) * cell, (row + 0.5) * cell); }
};

}  // namespace zsn::agent
