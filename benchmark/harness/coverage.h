// How much of the house the agent has seen: the harness's ground-truth
// measure (never shown to the agent). Each frame's depth rays are cast on the
// simulator's navigation grid (5 cm): the view fan from the camera through, per
// sampled pixel column, the farthest floor-plane point that column saw (a
// clamped far reading counts to max_depth; a too-near one sees nothing), filled.
// The observed share
// is the navigable area under those segments over the house's navigable area.
#pragma once

#include <opencv2/core.hpp>

#include "sim/api/types.h"
#include "sim/nav/nav_grid.h"

namespace zsn::bench {

class CoverageTracker {
 public:
  explicit CoverageTracker(const sim::NavGrid& nav, int stride = 4);
  void Add(const api::Observation& observation, const api::SensorSpec& sensor);
  // Observed navigable cells over all navigable cells, in [0, 1].
  double observed_share() const;
  const cv::Mat& seen() const { return seen_; }

 private:
  const sim::NavGrid& nav_;
  int stride_;
  cv::Mat seen_;
};

}  // namespace zsn::bench
