#include "agent/planning/path_follower.h"

#include <cmath>

namespace zsn::agent {

void PathFollower::SetPath(const std::vector<Eigen::Vector2d>& path) {
  path_ = path;
  next_ = path_.size() > 1 ? 1 : 0;
  needs_replan_ = false;
}

std::optional<api::Action> PathFollower::Next(const api::Pose& pose, bool collided) {
  if (collided) needs_replan_ = true;
  if (const std::optional<api::Action> a = recovery_.Next(collided)) return a;
  if (path_.empty()) return std::nullopt;
  const Eigen::Vector2d here(pose.x, pose.y);
  if ((path_.back() - here).norm() < config_.goal_tolerance) return std::nullopt;
  while (next_ + 1 < path_.size() && (path_[next_] - here).norm() < config_.reached) ++next_;
  const Eigen::Vector2d d = path_[next_] - here;
  double error = std::atan2(d.y(), d.x()) - pose.yaw;
  error = std::remainder(error, 2.0 * M_PI);
  if (std::abs(error) > 0.5 * config_.turn_step + 1e-9) {
    return error > 0 ? api::Action::kTurnLeft : api::Action::kTurnRight;
  }
  return api::Action::kMoveForward;
}

}  // namespace zsn::agent
