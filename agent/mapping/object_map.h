// Detections fused over frames into object hypotheses: per category, a
// detection within merge_distance of a hypothesis refines it (running mean of
// position, confidence summed from scores), else starts a new one. Every
// detection is kept with its spot (its 3D position), so a hypothesis's share
// asks, at the spots of its own detections, how many of the labels seen there
// were its category: a label the detector gave a spot once among many others
// (a chair called a sofa) stays a small share, while an object beside or
// under another (a toilet by the sink, a TV on its cabinet) keeps its own.
// A detection at the depth sensor's far clamp (range beyond far_range) has a
// direction but no range: it refines a hypothesis only while that has no
// ranged detection, takes no part in shares, and a hypothesis of such
// detections only is never Best (a lead to approach, not a place).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <limits>
#include <unordered_map>
#include <vector>

#include "agent/perception/detector.h"

namespace zsn::agent {

struct ObjectHypothesis {
  api::ObjectCategory category = api::ObjectCategory::kChair;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double confidence = 0.0;  // sum of detection scores
  int observations = 0;   // detections of this category fused into it
  int ranged = 0;         // of them at a known range (under far_range); the position is their mean when there are any
  int last_step = -1;
  std::vector<int> members;  // its detections (indices into the map's detections)
};

struct ObjectMapConfig {
  double merge_distance = 0.75;  // m, in the floor plane
  // m, in 3D: detections this near one another are of the same spot (their
  // labels compete); farther, of a neighbouring object. Masks' medians of one
  // object move about 0.2-0.3 m between views; a toilet stands 0.5-0.8 m from
  // its sink, a TV's median 0.4-0.6 m above its cabinet's.
  double share_distance = 0.35;
  // m: a detection whose median depth is this far or farther lies at the
  // sensor's clamp (the loop sets it from SensorSpec::max_depth).
  double far_range = std::numeric_limits<double>::infinity();
};

class ObjectMap {
 public:
  // share_distance must be positive (a ZSN_CHECK).
  explicit ObjectMap(const ObjectMapConfig& config = {});
  void Add(const std::vector<Detection>& detections, int step);
  const std::vector<ObjectHypothesis>& objects() const { return objects_; }
  // Over the hypothesis's detections, the labels of its category among all
  // the labels within share_distance of each: sum(own) / sum(own + other);
  // 0 for a hypothesis without detections.
  double Share(const ObjectHypothesis& h) const;
  // The most confident hypothesis of a category with at least min_ranged
  // ranged detections (at least one), min_confidence and min_share (Share),
  // or null.
  const ObjectHypothesis* Best(api::ObjectCategory category, double min_confidence = 0.0, double min_share = 0.0,
                               int min_ranged = 1) const;

 private:
  struct Spot {
    Eigen::Vector3d position;
    api::ObjectCategory category;
  };
  // Grid cells of share_distance: a spot's neighbours lie in the 27 cells around its own.
  int64_t Key(const Eigen::Vector3i& cell) const;
  Eigen::Vector3i CellOf(const Eigen::Vector3d& p) const;

  ObjectMapConfig config_;
  std::vector<ObjectHypothesis> objects_;
  std::vector<Spot> spots_;                             // every detection added
  std::unordered_map<int64_t, std::vector<int>> grid_;  // cell -> spots
};

}  // namespace zsn::agent
