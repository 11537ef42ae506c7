#include "agent/planning/field_follower.h"

#include <cmath>
#include <limits>

namespace zsn::agent {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

void FieldFollower::SetField(cv::Mat cost_to_go, cv::Mat traversable, const Eigen::Vector2d& origin) {
  cost_ = std::move(cost_to_go);
  traversable_ = std::move(traversable);
  origin_ = origin;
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

// The cost-to-go `lookahead` steps ahead on `heading`, or at the last
// passable point before it (plus what was not walked, so blocked headings
// lose); +inf when even the first step is blocked.
double FieldFollower::Value(const api::Pose& pose, double heading) const {
  const Eigen::Vector2d here(pose.x, pose.y), dir(std::cos(heading), std::sin(heading));
  double value = kInf;
  for (int i = 1; i <= config_.lookahead; ++i) {
    const Eigen::Vector2d p = here + dir * (config_.step * i);
    if (!Passable(p)) break;
    const double c = CostAt(p);
    if (!std::isfinite(c)) break;
    value = c + (config_.lookahead - i) * config_.step;
    // Reaching the goal on the way is as good as it gets.
    if (c < config_.goal_tolerance) return c;
  }
  return value;
}

std::optional<api::Action> FieldFollower::Next(const api::Pose& pose, bool collided) {
  if (collided) {
    needs_replan_ = true;
    if (++collisions_in_a_row_ >= config_.stuck_collisions && recovery_.empty()) {
      const api::Action turn = (recoveries_++ % 2 == 0) ? api::Action::kTurnLeft : api::Action::kTurnRight;
      recovery_ = {api::Action::kMoveForward, turn, turn, turn};  // played back to front
      collisions_in_a_row_ = 0;
    }
  } else {
    collisions_in_a_row_ = 0;
  }
  if (!recovery_.empty()) {
    const api::Action a = recovery_.back();
    recovery_.pop_back();
    return a;
  }
  if (cost_.empty()) return std::nullopt;
  const Eigen::Vector2d here(pose.x, pose.y);
  if (CostAt(here) < config_.goal_tolerance) return std::nullopt;
  const double now = CostAt(here);
  const double forward = Value(pose, pose.yaw);
  const double left = Value(pose, pose.yaw + config_.turn_step) + config_.turn_penalty;
  const double right = Value(pose, pose.yaw - config_.turn_step) + config_.turn_penalty;
  // Forward only while it gets nearer the goal and no turn saves more.
  if (std::isfinite(forward) && forward < now && forward <= left && forward <= right) return api::Action::kMoveForward;
  // Else turn toward the side with the better heading, one or two turns away
  // (facing away from the goal, both near headings may lose ground).
  const double l = std::min(left, Value(pose, pose.yaw + 2 * config_.turn_step) + 2 * config_.turn_penalty);
  const double r = std::min(right, Value(pose, pose.yaw - 2 * config_.turn_step) + 2 * config_.turn_penalty);
  if (!std::isfinite(l) && !std::isfinite(r)) {
    // Boxed in on every heading within 60 degrees: the far sides.
    const double l3 = Value(pose, pose.yaw + 3 * config_.turn_step), r3 = Value(pose, pose.yaw - 3 * config_.turn_step);
    return l3 <= r3 ? api::Action::kTurnLeft : api::Action::kTurnRight;
  }
  return l <= r ? api::Action::kTurnLeft : api::Action::kTurnRight;
}

}  // namespace zsn::agent
