#include "sim/api/types.h"

#include <cmath>

namespace zsn::api {

Eigen::Vector3d BackProject(const Pose& pose, const SensorSpec& s, int row, int col, double z) {
  return BackProjector(pose, s)(row, col, z);
}

BackProjector::BackProjector(const Pose& pose, const SensorSpec& s)
    : f_(s.focal()),
      half_width_(0.5 * s.width),
      half_height_(0.5 * s.height),
      c_(std::cos(pose.yaw)),
      sn_(std::sin(pose.yaw)),
      x_(pose.x),
      y_(pose.y),
      camera_height_(s.camera_height) {}

std::string_view ActionName(Action a) {
  switch (a) {
    case Action::kStop: return "stop";
    case Action::kMoveForward: return "move_forward";
    case Action::kTurnLeft: return "turn_left";
    case Action::kTurnRight: return "turn_right";
  }
  return "stop";
}

std::optional<Action> ActionFromName(std::string_view name) {
  for (Action a : {Action::kStop, Action::kMoveForward, Action::kTurnLeft, Action::kTurnRight}) {
    if (name == ActionName(a)) return a;
  }
  return std::nullopt;
}

std::optional<Action> ActionFromLetter(char c) {
  switch (c) {
    case 'S': case 's': return Action::kStop;
    case 'F': case 'f': return Action::kMoveForward;
    case 'L': case 'l': return Action::kTurnLeft;
    case 'R': case 'r': return Action::kTurnRight;
    default: return std::nullopt;
  }
}

double SensorSpec::focal() const { return 0.5 * width / std::tan(0.5 * hfov_deg * M_PI / 180.0); }

}  // namespace zsn::api
