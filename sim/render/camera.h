// The camera of the ObjectNav sensor: at the pose, camera_height above the
// floor, looking level along yaw, z up, HFOV from the sensor spec. The matrix
// maps the plan frame to clip space with rows flipped, so glReadPixels returns
// the top image row first.
#pragma once

#include <Eigen/Core>

#include "sim/api/types.h"

namespace zsn::sim {

inline constexpr double kNearPlane = 0.05;
inline constexpr double kFarPlane = 60.0;

Eigen::Matrix4f ViewProjection(const api::Pose& pose, const api::SensorSpec& sensor);

}  // namespace zsn::sim
