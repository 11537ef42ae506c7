// SUC and EPP (DESIGN.md, docs/metrics.md): an agent's room-type map judged
// against the ground-truth room raster of sim/nav, on the agent's cells. Each
// map cell takes the true room type at its centre (the raster cell holding
// it); cells outside every room (-1: walls, outside, beyond the raster) are
// left out of every count.
//   SUC = observed cells whose believed type is the true one / observed cells
//         (an observed cell without a type counts as a disagreement)
//   EPP = predicted cells (not observed) whose type is the true one / observed cells
// Both are NaN when the agent observed no cell inside a room.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "agent/api/room_type_map.h"

namespace zsn::bench {

struct RoomTruth {           // the ground-truth raster (sim::NavGrid::room_type and its grid)
  cv::Mat room_type;         // CV_32S, api::RoomType or -1
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // corner of cell (0, 0); row = y
  double cell = 0.05;
};

struct RoomMapScore {
  int observed = 0;          // observed cells inside rooms
  int observed_correct = 0;
  int observed_untyped = 0;  // observed cells inside rooms without a believed type
  int predicted = 0;         // predicted cells inside rooms
  int predicted_correct = 0;
  int observed_no_living = 0, observed_correct_no_living = 0;  // the same without living-room cells
  double suc = 0.0, epp = 0.0;
  double suc_no_living = 0.0;     // the paper's remark: living rooms are easy and large
  double predicted_precision = 0.0;  // correct / predicted (NaN without predictions)
};

// `confusion`, when given: counts of observed cells [true type][believed type + 1] (column 0: no type) added.
RoomMapScore ScoreRoomMap(const agent::RoomTypeMap& map, const RoomTruth& truth,
                          std::vector<std::vector<int>>* confusion = nullptr);

}  // namespace zsn::bench
