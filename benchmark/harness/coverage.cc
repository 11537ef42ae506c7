#include "benchmark/harness/coverage.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace zsn::bench {

CoverageTracker::CoverageTracker(const sim::NavGrid& nav, int stride) : nav_(nav), stride_(std::max(1, stride)) {
  seen_ = cv::Mat::zeros(nav.navigable().size(), CV_8U);
}

void CoverageTracker::Add(const api::Observation& o, const api::SensorSpec& s) {
  const scenes::GridSpec& g = nav_.spec();
  const cv::Point eye = g.ToCell(scenes::Vec2(o.pose.x, o.pose.y));
  // The view fan: the eye, then each column's farthest point left to right
  // (star-shaped from the eye, so one filled polygon).
  std::vector<cv::Point> fan{eye};
  const api::BackProjector back_project(o.pose, s);
  for (int col = stride_ / 2; col < o.depth.width; col += stride_) {
    double best = 0.0;
    Eigen::Vector3d far = Eigen::Vector3d::Zero();
    for (int row = stride_ / 2; row < o.depth.height; row += stride_) {
      const double z = o.depth.at(row, col);
      if (z <= s.min_depth + 1e-3) continue;  // too near: no known extent
      const Eigen::Vector3d p = back_project(row, col, z);
      const double d = std::hypot(p.x() - o.pose.x, p.y() - o.pose.y);
      if (d > best) {
        best = d;
        far = p;
      }
    }
    fan.push_back(best > 0.0 ? g.ToCell(scenes::Vec2(far.x(), far.y())) : eye);
  }
  if (fan.size() >= 3) cv::fillPoly(seen_, std::vector<std::vector<cv::Point>>{fan}, cv::Scalar(255), cv::LINE_8);
}

double CoverageTracker::observed_share() const {
  const int all = cv::countNonZero(nav_.navigable());
  if (all == 0) return 0.0;
  return static_cast<double>(cv::countNonZero(seen_ & nav_.navigable())) / all;
}

}  // namespace zsn::bench
