// Path planning on the agent's 2D map with OMPL: a 2D state space over the map,
// states valid where the robot's centre may be (explored free cells clear of
// obstacles by the robot radius), RRT-Connect with every random source seeded
// (samplers, planner, simplifier; linear nearest neighbours), states sampled
// uniformly over the traversable cells rather than the whole map, an iteration cap
// (no wall-clock deadline: nothing an episode decides may depend on the
// machine's load), then path simplification. A failure is a status
// with the reason, never a hang. OMPL stays inside this module.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace zsn::agent {

struct PlannerConfig {
  unsigned max_iterations = 20000;
  double resolution = 0.1;        // map cell, m (validity checked every half cell along motions)
  bool simplify = true;
};

struct PlanResult {
  bool ok = false;
  std::string reason;                  // why there is no path
  std::vector<Eigen::Vector2d> path;   // plan frame, start first
  double length = 0.0;
};

// `traversable`: CV_8U, 255 where the robot's centre may be; `origin`: the plan
// coordinates of cell (0, 0)'s corner. The same inputs and seed give the same path.
PlanResult PlanPath(const cv::Mat& traversable, const Eigen::Vector2d& origin, const Eigen::Vector2d& start,
                    const Eigen::Vector2d& goal, uint64_t seed, const PlannerConfig& config = {});

// The OMPL version compiled against ("1.5.2"), for run.json.
std::string OmplVersion();

}  // namespace zsn::agent
