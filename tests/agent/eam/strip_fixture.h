// A hand-made map for the tests of what lies beyond a frontier (beyond_test,
// mhr_policy_test): 12 m square, origin (-6, -6), 0.1 m cells, of which the
// robot has seen a hallway strip, x in [-2, 2], y in [-1, 1]; the rest is
// unknown. A frontier at each end of the strip (x = -2 and x = +2).
#pragma once

#include <vector>

#include "agent/eam/eam.h"
#include "agent/mapping/frontiers.h"

namespace zsn::agent::eam::testing {

inline MapFrame StripFrame() {
  MapFrame frame;
  frame.resolution = 0.1;
  frame.origin = Eigen::Vector2d(-6.0, -6.0);
  frame.grid = cv::Mat(120, 120, CV_8U, cv::Scalar(static_cast<int>(Cell::kUnknown)));
  frame.grid(cv::Rect(40, 50, 40, 20)).setTo(static_cast<int>(Cell::kFree));
  return frame;
}

// The strip seen as a hallway, and the occupancy read.
inline void SeeStrip(EnvironmentalAttributesMap& eam, const MapFrame& frame) {
  RoomVector hallway{};
  hallway[static_cast<int>(api::RoomType::kHallway)] = 1.0f;
  for (int y = 50; y < 70; y += 2) {
    for (int x = 40; x < 80; x += 2) eam.AddEvidence(eam.ToCell(frame.Center({x, y})), hallway);
  }
  eam.SetOccupancy(frame);
}

// The left end, then the right end, with their path lengths from the robot.
inline std::vector<Frontier> StripEnds(const MapFrame& frame, double left_path, double right_path) {
  std::vector<Frontier> out;
  for (int column : {40, 79}) {
    Frontier f;
    for (int y = 50; y < 70; ++y) f.cells.push_back({column, y});
    f.centroid = frame.Center({column, 60});
    f.waypoint = f.centroid;
    f.waypoint_cell = {column, 60};
    f.path_length = column == 40 ? left_path : right_path;
    out.push_back(f);
  }
  return out;
}

}  // namespace zsn::agent::eam::testing
