// Detections fused over frames into object hypotheses: per category, a
// detection within merge_distance of a hypothesis refines it (running mean of
// position, confidence summed from scores, cells under it kept), else starts a
// new one.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "agent/perception/detector.h"

namespace zsn::agent {

struct ObjectHypothesis {
  api::ObjectCategory category = api::ObjectCategory::kChair;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double confidence = 0.0;  // sum of detection scores
  int observations = 0;   // detections of this category fused into it
  int nearby = 0;         // detections of any category within merge_distance
  int last_step = -1;
  // The share of what was detected here that said this category: a confused
  // label (a chair seen once as a sofa) stays a small share.
  double share() const { return nearby > 0 ? static_cast<double>(observations) / nearby : 0.0; }
};

struct ObjectMapConfig {
  double merge_distance = 0.75;  // m, in the floor plane
};

class ObjectMap {
 public:
  explicit ObjectMap(const ObjectMapConfig& config = {}) : config_(config) {}
  void Add(const std::vector<Detection>& detections, int step);
  const std::vector<ObjectHypothesis>& objects() const { return objects_; }
  // The most confident hypothesis of a category with at least min_confidence
  // and at least min_share of the detections around it, or null.
  const ObjectHypothesis* Best(api::ObjectCategory category, double min_confidence = 0.0,
                               double min_share = 0.0) const;

 private:
  ObjectMapConfig config_;
  std::vector<ObjectHypothesis> objects_;
};

}  // namespace zsn::agent
