#include "agent/mapping/object_map.h"

#include <cmath>

namespace zsn::agent {

void ObjectMap::Add(const std::vector<Detection>& detections, int step) {
  for (const Detection& d : detections) {
    ObjectHypothesis* match = nullptr;
    double best = config_.merge_distance;
    for (ObjectHypothesis& h : objects_) {
      if (h.category != d.category) continue;
      const double dist = (h.position.head<2>() - d.position.head<2>()).norm();
      if (dist <= best) {
        best = dist;
        match = &h;
      }
    }
    if (!match) {
      objects_.push_back({d.category, d.position, 0.0, 0, 0, step});
      match = &objects_.back();
      // What was seen here before, under any label, counts as nearby.
      for (const ObjectHypothesis& h : objects_) {
        if (&h != match && (h.position.head<2>() - d.position.head<2>()).norm() <= config_.merge_distance) {
          match->nearby += h.observations;
        }
      }
    }
    for (ObjectHypothesis& h : objects_) {
      if ((h.position.head<2>() - d.position.head<2>()).norm() <= config_.merge_distance) ++h.nearby;
    }
    match->position = (match->position * match->observations + d.position) / (match->observations + 1);
    match->observations += 1;
    match->confidence += d.score;
    match->last_step = step;
  }
}

const ObjectHypothesis* ObjectMap::Best(api::ObjectCategory category, double min_confidence, double min_share) const {
  const ObjectHypothesis* best = nullptr;
  for (const ObjectHypothesis& h : objects_) {
    if (h.category != category || h.confidence < min_confidence || h.share() < min_share) continue;
    if (!best || h.confidence > best->confidence) best = &h;
  }
  return best;
}

}  // namespace zsn::agent
