#include "agent/planning/path_follower.h"

#include <cmath>

namespace zsn::agent {

void PathFollower::SetPath(const std::vector<Eigen::Vector2d>& path) {
  path_ = path;
  next_ = path_.size() > 1 ? 1 : 0;
  needs_replan_ = false;
}

std::optional<api::Action> PathFollower::Next(const api::Pose& pose, bool collided) {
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
