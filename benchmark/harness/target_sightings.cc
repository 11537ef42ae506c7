#include "benchmark/harness/target_sightings.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "scenes/layout/layout.h"

namespace zsn::bench {
namespace {

// Distance from a point to a polygon (0 inside).
double DistanceToPolygon(const Eigen::Vector2d& p, const scenes::Polygon& poly) {
  if (scenes::Contains(poly, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

TargetTruth OfInstance(const sim::SceneModel& scene, int id, api::ObjectCategory target) {
  const std::optional<api::ObjectCategory> c = scene.CategoryOf(id);
  if (!c) return TargetTruth::kNothing;
  if (*c != target) return TargetTruth::kOtherObject;
  return scene.nav().ViewPoints(id).empty() ? TargetTruth::kTargetNoView : TargetTruth::kTarget;
}

}  // namespace

TargetTruth JudgeDetection(const api::Detection& d, const api::Image<uint32_t>& instance, const sim::SceneModel& scene,
                           api::ObjectCategory target) {
  std::map<uint32_t, int> votes;
  for (int p : d.pixels) {
    if (p >= 0 && static_cast<size_t>(p) < instance.data.size()) ++votes[instance.data[static_cast<size_t>(p)]];
  }
  uint32_t id = 0;
  int most = 0;
  for (const auto& [k, n] : votes) {
    if (n > most || (n == most && id == 0)) most = n, id = k;  // a tie goes to an object, not to the background
  }
  return id == 0 ? TargetTruth::kNothing : OfInstance(scene, static_cast<int>(id), target);
}

TargetTruth JudgePoint(const Eigen::Vector2d& p, const sim::SceneModel& scene, api::ObjectCategory target, double near) {
  double best_target = near, best_other = near;
  int target_id = 0;
  bool other = false;
  for (const scenes::ObjectInstance& o : scene.layout().objects) {
    const double d = DistanceToPolygon(p, scenes::Footprint(o));
    if (o.category == target) {
      if (d <= best_target) best_target = d, target_id = o.id;
    } else if (d <= best_other) {
      best_other = d, other = true;
    }
  }
  if (target_id > 0) return OfInstance(scene, target_id, target);
  return other ? TargetTruth::kOtherObject : TargetTruth::kNothing;
}

bool Stuck(const std::vector<api::Pose>& trajectory, int window, double radius) {
  if (window <= 0 || trajectory.size() < static_cast<size_t>(window)) return false;
  const size_t from = trajectory.size() - static_cast<size_t>(window);
  Eigen::Vector2d lo(trajectory[from].x, trajectory[from].y), hi = lo;
  for (size_t i = from; i < trajectory.size(); ++i) {
    const Eigen::Vector2d p(trajectory[i].x, trajectory[i].y);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Every pose within `radius` of the box's centre: the box's half diagonal.
  return 0.5 * (hi - lo).norm() <= radius;
}

double PathAfter(const std::vector<api::Pose>& trajectory, int step) {
  if (step < 0) return -1.0;
  double after = 0.0;
  for (size_t i = static_cast<size_t>(step) + 1; i < trajectory.size(); ++i) {
    after += std::hypot(trajectory[i].x - trajectory[i - 1].x, trajectory[i].y - trajectory[i - 1].y);
  }
  return after;
}

double TargetSightings::DistanceAt(const api::Pose& pose) const {
  return scene_.nav().GeodesicToCategory(pose.x, pose.y, target_);
}

void TargetSightings::Observe(const api::Observation& o, const api::Image<uint32_t>& instance) {
  for (const api::Detection& d : o.detections) {
    if (d.category != target_) continue;
    const TargetTruth t = JudgeDetection(d, instance, scene_, target_);
    if (first_.step < 0) first_ = {o.step, DistanceAt(o.pose)};
    if (t == TargetTruth::kTarget) {
      ++true_;
      if (first_true_.step < 0) first_true_ = {o.step, DistanceAt(o.pose)};
    } else if (t == TargetTruth::kNothing) {
      ++false_;
    } else {
      ++confused_;  // another object, or a target instance no cell sees (not a goal)
    }
  }
}

}  // namespace zsn::bench
