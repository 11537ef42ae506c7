// Follows a cost-to-go field with the discrete actions (Habitat's greedy
// geodesic follower, on the agent's own map): the field is a grid search from
// the goal over the traversable cells (core/grid_search.h), and each step
// rates every heading the robot can turn to by the best cost-to-go within
// `lookahead` forward steps on it, plus `turn_penalty` per turn needed, among
// the headings whose first step gets nearer the goal; it moves forward when
// the current heading is best, else turns toward the best one. So the robot
// turns only when that saves more than the turns cost, instead of correcting
// toward each waypoint (which zigzags with 30-degree turns). No heading gets
// nearer: the path ends with a replan request. A collision asks for a replan; three in
// a row start a recovery (a quarter turn, alternating sides, then a step).
// The goal is reached when the cost-to-go is under `goal_tolerance`, or the
// robot stands that near the goal's point within a step of it on the field
// (the field is weighted: a cell by a wall costs up to three times its
// length, so the cells next to a goal by a wall may all cost more than the
// tolerance), or it bumps into something within a step of it on the field
// (something the map does not show stands between: pressing on only slides it
// to and fro, turning back at each end).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "agent/planning/stuck_recovery.h"
#include "sim/api/types.h"

namespace zsn::agent {

struct FieldFollowerConfig {
  double resolution = 0.1;       // m per cell
  double step = 0.25;            // the simulator's forward step
  double turn_step = M_PI / 6;   // the simulator's turn
  int lookahead = 3;             // forward steps to look ahead on each heading
  double turn_penalty = 0.15;    // m of cost-to-go a turn must save
  double goal_tolerance = 0.2;   // m of cost-to-go, or of distance to the goal, at which it is reached
  int stuck_collisions = 3;
};

class FieldFollower {
 public:
  explicit FieldFollower(const FieldFollowerConfig& config = {})
      : config_(config), recovery_(config.stuck_collisions) {}
  // `cost_to_go`: CV_32F, metres (weighted) to the goal, +inf where not
  // reached; `traversable`: CV_8U, where a step may end (looser than the
  // cells the field was searched over: the robot may stand off them, near a
  // wall, and must be able to step back on); `origin`: plan coordinates of cell (0, 0)'s corner;
  // `goal`: the point the field leads to (plan coordinates).
  void SetField(cv::Mat cost_to_go, cv::Mat traversable, const Eigen::Vector2d& origin, const Eigen::Vector2d& goal);
  void Clear();
  bool has_field() const { return !cost_.empty(); }
  // The next action; nullopt when the goal is reached (or there is no field).
  std::optional<api::Action> Next(const api::Pose& pose, bool collided);
  bool needs_replan() const { return needs_replan_; }
  int recoveries() const { return recovery_.started(); }
  // Cost-to-go at a point (the nearest reached cell within two cells); +inf off the field.
  double CostAt(const Eigen::Vector2d& p) const;

 private:
  bool Passable(const Eigen::Vector2d& p) const;
  double Value(const api::Pose& pose, double heading) const;
  bool Reached(const Eigen::Vector2d& here, double cost, bool collided) const;  // cost: CostAt(here)
  FieldFollowerConfig config_;
  cv::Mat cost_, traversable_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero(), goal_ = Eigen::Vector2d::Zero();
  StuckRecovery recovery_;
  bool needs_replan_ = false;
};

}  // namespace zsn::agent
