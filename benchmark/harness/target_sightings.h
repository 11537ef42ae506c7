// The target as the harness sees it during an episode (ground truth; the
// agent never sees any of this): every detection of the target category in
// the observations, judged by the instance under its mask (a real target
// instance, an object of another category, or nothing: a false positive);
// the first of them and the first true one, with the robot's geodesic
// distance to the goal then; and what lies at a point the agent took for its
// target. The failure taxonomy (benchmark/metrics/failure_reasons.h) reads it.
#pragma once

#include <limits>
#include <vector>

#include "benchmark/metrics/failure_reasons.h"
#include "core/taxonomy.h"
#include "sim/api/types.h"
#include "sim/env/scene_model.h"

namespace zsn::bench {

struct Sighting {
  int step = -1;  // -1: never
  double distance = std::numeric_limits<double>::quiet_NaN();  // m, geodesic from the robot to the goal then
};

// The object under most of a detection's mask: kTarget / kTargetNoView for an
// instance of `target` (with or without view points), kOtherObject, kNothing.
TargetTruth JudgeDetection(const api::Detection& d, const api::Image<uint32_t>& instance, const sim::SceneModel& scene,
                           api::ObjectCategory target);

// What lies at a plan point: the nearest object whose footprint is within
// `near` m, an instance of the target preferred (kTarget or kTargetNoView),
// else another object (kOtherObject), else kNothing.
TargetTruth JudgePoint(const Eigen::Vector2d& p, const sim::SceneModel& scene, api::ObjectCategory target,
                       double near = 0.75);

// Whether the robot stayed within `radius` m of one point over the last
// `window` poses of the trajectory (false for a shorter one).
bool Stuck(const std::vector<api::Pose>& trajectory, int window = 100, double radius = 1.0);

// Metres walked after pose `step` of the trajectory (pose 0 is the start); 0
// past its end, -1 for step -1.
double PathAfter(const std::vector<api::Pose>& trajectory, int step);

class TargetSightings {
 public:
  TargetSightings(const sim::SceneModel& scene, api::ObjectCategory target) : scene_(scene), target_(target) {}
  // One observation, with the simulator's detections, and the frame's
  // instance ids (sim::Env::instance()) to judge them by.
  void Observe(const api::Observation& o, const api::Image<uint32_t>& instance);

  const Sighting& first() const { return first_; }        // any detection of the target category
  const Sighting& first_true() const { return first_true_; }  // the first on a real target instance
  int true_detections() const { return true_; }
  int confused_detections() const { return confused_; }   // on an object of another category
  int false_detections() const { return false_; }         // on no object
  // The robot's geodesic distance to the goal from a pose.
  double DistanceAt(const api::Pose& pose) const;

 private:
  const sim::SceneModel& scene_;
  api::ObjectCategory target_;
  Sighting first_, first_true_;
  int true_ = 0, confused_ = 0, false_ = 0;
};

}  // namespace zsn::bench
