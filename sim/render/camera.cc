#include "sim/render/camera.h"

#include <Eigen/Geometry>
#include <cmath>

namespace zsn::sim {

Eigen::Matrix4f ViewProjection(const api::Pose& pose, const api::SensorSpec& s) {
  const Eigen::Vector3d eye(pose.x, pose.y, s.camera_height);
  const Eigen::Vector3d f(std::cos(pose.yaw), std::sin(pose.yaw), 0.0);
  const Eigen::Vector3d side = f.cross(Eigen::Vector3d(0, 0, 1)).normalized();
  const Eigen::Vector3d u = side.cross(f);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = side.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = -f.transpose();
  view(0, 3) = -side.dot(eye);
  view(1, 3) = -u.dot(eye);
  view(2, 3) = f.dot(eye);
  const double tan_x = std::tan(0.5 * s.hfov_deg * M_PI / 180.0);
  const double tan_y = tan_x * s.height / s.width;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = 1.0 / tan_x;
  proj(1, 1) = -1.0 / tan_y;  // flipped: the top row is read back first
  proj(2, 2) = -(kFarPlane + kNearPlane) / (kFarPlane - kNearPlane);
  proj(2, 3) = -2.0 * kFarPlane * kNearPlane / (kFarPlane - kNearPlane);
  proj(3, 2) = -1.0;
  return (proj * view).cast<float>();
}

}  // namespace zsn::sim
