// Shared by the planning tests: a point robot with the simulator's steps and
// a walled test map.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>

#include "sim/api/types.h"

namespace zsn::agent::testing {

// A point robot with the simulator's steps: 0.25 m forward, 30-degree turns.
inline api::Pose Apply(api::Pose p, api::Action a) {
  if (a == api::Action::kMoveForward) {
    p.x += 0.25 * std::cos(p.yaw);
    p.y += 0.25 * std::sin(p.yaw);
  } else if (a == api::Action::kTurnLeft) {
    p.yaw += M_PI / 6;
  } else if (a == api::Action::kTurnRight) {
    p.yaw -= M_PI / 6;
  }
  return p;
}

// 10 m x 6 m at 0.1 m: a wall at x = 5 m from y = 0 to 4.5 m; the way round is
// through the 1.5 m gap at the top.
inline cv::Mat Walled() {
  cv::Mat m(60, 100, CV_8U, cv::Scalar(255));
  m(cv::Rect(48, 0, 4, 45)).setTo(0);
  return m;
}

// The segment a-b (plan frame, 0.1 m cells from the origin) crosses only passable cells.
inline bool Clear(const cv::Mat& m, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  for (int k = 0; k <= 200; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (k / 200.0);
    if (!m.at<uint8_t>(static_cast<int>(p.y() / 0.1), static_cast<int>(p.x() / 0.1))) return false;
  }
  return true;
}

}  // namespace zsn::agent::testing
