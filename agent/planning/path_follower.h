// Turns a path into the discrete actions: drop the waypoints already reached,
// turn toward the next one when the heading is off by more than half a turn
// step, else move forward. A collision asks the caller to replan; three in a row
// start a recovery (a quarter turn, alternating sides, then a step forward).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "agent/planning/stuck_recovery.h"
#include "sim/api/types.h"

namespace zsn::agent {

struct FollowerConfig {
  double reached = 0.3;          // m: a waypoint this close counts as passed
  double goal_tolerance = 0.15;  // m: the last waypoint this close ends the path
  double turn_step = M_PI / 6;   // the simulator's turn
  int stuck_collisions = 3;
};

class PathFollower {
 public:
  explicit PathFollower(const FollowerConfig& config = {}) : config_(config), recovery_(config.stuck_collisions) {}
  void SetPath(const std::vector<Eigen::Vector2d>& path);
  // The next action; nullopt when the path is done (or empty).
  std::optional<api::Action> Next(const api::Pose& pose, bool collided);
  bool needs_replan() const { return needs_replan_; }
  bool recovering() const { return recovery_.active(); }
  int recoveries() const { return recovery_.started(); }  // recoveries started since construction
  const std::vector<Eigen::Vector2d>& path() const { return path_; }

 private:
  FollowerConfig config_;
  std::vector<Eigen::Vector2d> path_;
  size_t next_ = 0;
  StuckRecovery recovery_;
  bool needs_replan_ = false;
};

}  // namespace zsn::agent
