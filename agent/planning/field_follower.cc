#include "agent/planning/field_follower.h"

#include <cmath>
#include <limits>

namespace zsn::agent {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void FieldFollower::SetField(cv::Mat cost_to_go, cv::Mat traversable, const Eigen::Vector2d& origin,
                             const Eigen::Vector2d& goal) {
  cost_ = std::move(cost_to_go);
  traversable_ = std::move(traversable);
  origin_ = origin;
  goal_ = goal;
  needs_replan_ = false;
}

void FieldFollower::Clear() {
  cost_.release();
  traversable_.release();
}

double FieldFollower::CostAt(const Eigen::Vector2d& p) const {
  if (cost_.empty()) return kInf;
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / config_.resolution));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / config_.resolution));
  // The cell itself, else the cheapest reached cell within two cells plus the way to it.
  double best = kInf;
  for (int r = 0; r <= 2 && !std::isfinite(best); ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= cost_.cols || y >= cost_.rows) continue;
        const float c = cost_.at<float>(y, x);
        if (std::isfinite(c)) best = std::min(best, c + std::hypot(dx, dy) * config_.resolution);
      }
    }
  }
  return best;
}

bool FieldFollower::Passable(const Eigen::Vector2d& p) const {
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / config_.resolution));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / config_.resolution));
  return cx >= 0 && cy >= 0 && cx < traversable_.cols && cy < traversable_.rows && traversable_.at<uint8_t>(cy, cx);
}

// The best cost-to-go within `lookahead` forward steps on `heading` (each
// point up to the first blocked one), plus the steps not walked, so that a
// heading that runs into a wall, or past the goal, loses; +inf when even the
// first step is blocked.
double FieldFollower::Value(const api::Pose& pose, double heading) const {
  const Eigen::Vector2d here(pose.x, pose.y), dir(std::cos(heading), std::sin(heading));
  double value = kInf;
  for (int i = 1; i <= config_.lookahead; ++i) {
    const Eigen::Vector2d p = here + dir * (config_.step * i);
    if (!Passable(p)) break;
    const double c = CostAt(p);
    if (!std::isfinite(c)) break;
    value = std::min(value, c + (config_.lookahead - i) * config_.step);
  }
  return value;
}

bool FieldFollower::Reached(const Eigen::Vector2d& here, double cost, bool collided) const {
  if (cost < config_.goal_tolerance) return true;
  const bool within_a_step = cost < config_.goal_tolerance + config_.step;
  return within_a_step && (collided || (here - goal_).norm() < config_.goal_tolerance);
}

std::optional<api::Action> FieldFollower::Next(const api::Pose& pose, bool collided) {
  if (collided) needs_replan_ = true;
  const Eigen::Vector2d here(pose.x, pose.y);
  const double now = CostAt(here);  // +inf without a field
  if (!recovery_.active() && Reached(here, now, collided)) return std::nullopt;
  if (const std::optional<api::Action> a = recovery_.Next(collided)) return a;
  if (cost_.empty()) return std::nullopt;
  // Every heading the robot can turn to: k turns left (k > 0) or right
  // (k < 0), worth its look-ahead value plus k turn penalties, if its first
  // step gets nearer the goal. Turn toward the best one (forward when it is
  // the current heading). After a turn the same heading stays best (every
  // candidate on that side lost one penalty), so the robot does not swing.
  std::optional<int> best;
  double best_value = kInf;
  for (int m = 0; m <= 6; ++m) {
    for (int k : {m, -m}) {
      if (m == 0 && k != 0) continue;
      if (m == 6 && k < 0) continue;  // +180 and -180 are one heading
      const double h = pose.yaw + k * config_.turn_step;
      const Eigen::Vector2d first = here + config_.step * Eigen::Vector2d(std::cos(h), std::sin(h));
      if (!Passable(first) || !(CostAt(first) < now)) continue;
      const double v = Value(pose, h) + std::abs(k) * config_.turn_penalty;
      if (v < best_value) {
        best_value = v;
        best = k;
      }
      if (m == 0) break;
    }
  }
  if (!best) {
    // No heading gets nearer: the map changed under the field; ask for a new one.
    needs_replan_ = true;
    return std::nullopt;
  }
  if (*best == 0) return api::Action::kMoveForward;
  return *best > 0 ? api::Action::kTurnLeft : api::Action::kTurnRight;
}

}  // namespace zsn::agent
