#include "agent/mapping/object_map.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace zsn::agent {

ObjectMap::ObjectMap(const ObjectMapConfig& config) : config_(config) {
  ZSN_CHECK(config_.share_distance > 0.0);
}

Eigen::Vector3i ObjectMap::CellOf(const Eigen::Vector3d& p) const {
  const double s = config_.share_distance;
  return {static_cast<int>(std::floor(p.x() / s)), static_cast<int>(std::floor(p.y() / s)),
          static_cast<int>(std::floor(p.z() / s))};
}

int64_t ObjectMap::Key(const Eigen::Vector3i& c) const {
  // 21 bits a coordinate: cells of 0.35 m span +-367 km.
  auto part = [](int v) { return static_cast<int64_t>(v + (1 << 20)) & ((int64_t{1} << 21) - 1); };
  return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
}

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
      objects_.push_back({d.category, d.position, 0.0, 0, 0, step, {}});
      match = &objects_.back();
    }
    const bool far = d.distance >= config_.far_range;
    if (!far) {
      // The mean of the ranged detections (the far ones' positions dropped at the first).
      match->position = (match->position * match->ranged + d.position) / (match->ranged + 1);
      match->ranged += 1;
    } else if (match->ranged == 0) {
      match->position = (match->position * match->observations + d.position) / (match->observations + 1);
    }
    match->observations += 1;
    match->confidence += d.score;
    match->last_step = step;
    if (far) continue;  // no spot: its position is not the object's
    const int index = static_cast<int>(spots_.size());
    match->members.push_back(index);
    spots_.push_back({d.position, d.category});
    grid_[Key(CellOf(d.position))].push_back(index);
  }
}

double ObjectMap::Share(const ObjectHypothesis& h) const {
  const double r2 = config_.share_distance * config_.share_distance;
  double own = 0.0, all = 0.0;
  for (int m : h.members) {
    const Eigen::Vector3d& p = spots_[static_cast<size_t>(m)].position;
    const Eigen::Vector3i c = CellOf(p);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid_.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid_.end()) continue;
          for (int k : it->second) {
            const Spot& s = spots_[static_cast<size_t>(k)];
            if ((s.position - p).squaredNorm() > r2) continue;
            all += 1.0;
            own += s.category == h.category;
          }
        }
      }
    }
  }
  return all > 0.0 ? own / all : 0.0;
}

const ObjectHypothesis* ObjectMap::Best(api::ObjectCategory category, double min_confidence, double min_share,
                                        int min_ranged) const {
  const ObjectHypothesis* best = nullptr;
  for (const ObjectHypothesis& h : objects_) {
    if (h.category != category || h.ranged < std::max(1, min_ranged) || h.confidence < min_confidence) continue;
    if (best && h.confidence <= best->confidence) continue;
    if (min_share > 0.0 && Share(h) < min_share) continue;
    best = &h;
  }
  return best;
}

}  // namespace zsn::agent
