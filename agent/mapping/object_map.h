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
  int observations = 0;
  int last_step = -1;
};

struct ObjectMapConfig {
  double merge_distance = 0.75;  // m, in the floor plane
};

class ObjectMap {
 public:
  explicit ObjectMap(const ObjectMapConfig& config = {}) : config_(config) {}
  void Add(const std::vector<Detection>& detections, int step);
  const std::vector<ObjectHypothesis>& objects() const { return objects_; }
  // The most confident hypothesis of a category with at least min_confidence, or null.
  const ObjectHypothesis* Best(api::ObjectCategory category, double min_confidence = 0.0) const;

 private:
  ObjectMapConfig config_;
  std::vector<ObjectHypothesis> objects_;
};

}  // namespace zsn::agent
