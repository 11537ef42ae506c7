#include "sim/perception/instance_detector.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/rng.h"
#include "sim/api/types.h"

namespace zsn::sim {
namespace {

using O = api::ObjectCategory;

double Median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

const std::vector<api::ObjectCategory>& SimilarCategories(api::ObjectCategory c) {
  static const std::map<O, std::vector<O>> table = {
      {O::kChair, {O::kStool, O::kSeating, O::kSofa}},
      {O::kSofa, {O::kSeating, O::kBed, O::kChair}},
      {O::kBed, {O::kSofa}},
      {O::kTable, {O::kCounter, O::kCabinet}},
      {O::kCounter, {O::kTable, O::kCabinet}},
      {O::kCabinet, {O::kChestOfDrawers, O::kShelving, O::kFurniture}},
      {O::kChestOfDrawers, {O::kCabinet}},
      {O::kShelving, {O::kCabinet}},
      {O::kTvMonitor, {O::kPicture, O::kMirror}},
      {O::kPicture, {O::kTvMonitor, O::kMirror}},
      {O::kMirror, {O::kPicture}},
      {O::kSink, {O::kBathtub, O::kToilet}},
      {O::kToilet, {O::kSink}},
      {O::kBathtub, {O::kSink, O::kShower}},
      {O::kShower, {O::kBathtub}},
      {O::kStool, {O::kChair}},
      {O::kRefrigerator, {O::kCabinet, O::kAppliances}},
      {O::kStove, {O::kAppliances, O::kCounter}},
      {O::kWashingMachine, {O::kAppliances}},
      {O::kPlant, {O::kLighting}},
  };
  static const std::vector<O> none;
  auto it = table.find(c);
  return it == table.end() ? none : it->second;
}

std::optional<InstanceDetectorConfig> DetectorPreset(const std::string& name) {
  InstanceDetectorConfig c;
  if (name == "default") return c;
  if (name == "open-vocabulary") {
    c.recall = 0.8;
    c.min_pixels = 40;
    c.far_recall = 0.25;
    c.false_positive_rate = 0.15;
    c.confusion = 0.15;
    return c;
  }
  if (name == "ideal") {
    c.recall = 1.0;
    c.min_pixels = 1;
    c.far_recall = 1.0;
    c.false_positive_rate = 0.0;
    c.confusion = 0.0;
    c.ideal = true;
    return c;
  }
  return std::nullopt;
}

const std::vector<std::string>& DetectorPresetNames() {
  static const std::vector<std::string> names = {"default", "open-vocabulary", "ideal"};
  return names;
}

std::unique_ptr<InstanceDetector> InstanceDetector::Make(const InstanceDetectorConfig& config) {
  return std::unique_ptr<InstanceDetector>(new InstanceDetector(config));
}

void InstanceDetector::Reset(const std::map<int, api::ObjectCategory>& semantics, uint64_t seed) {
  semantics_ = semantics;
  seed_ = seed;
}

std::vector<api::Detection> InstanceDetector::Detect(const api::Image<uint32_t>& instance, const api::Image<float>& depth,
                                                   const api::Pose& pose, int step, const api::SensorSpec& s) const {
  // One random stream per (episode seed, step): the same run gives the same detections.
  Rng rng(seed_ ^ (0x9e3779b97f4a7c15ULL * static_cast<uint64_t>(step + 1)));
  const int w = instance.width, h = instance.height;
  std::unordered_map<uint32_t, api::Detection> by_instance;
  std::vector<int> structure;  // pixels of no object, for false positives
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const uint32_t id = instance.at(r, c);
      if (id == 0) {
        if ((r % 8 == 0) && (c % 8 == 0)) structure.push_back(r * w + c);
        continue;
      }
      api::Detection& d = by_instance[id];
      if (d.pixels.empty()) {
        d.min_row = d.max_row = r;
        d.min_col = d.max_col = c;
      }
      d.pixels.push_back(r * w + c);
      d.min_row = std::min(d.min_row, r);
      d.max_row = std::max(d.max_row, r);
      d.min_col = std::min(d.min_col, c);
      d.max_col = std::max(d.max_col, c);
    }
  }
  std::vector<uint32_t> ids;
  for (const auto& [id, d] : by_instance) ids.push_back(id);
  std::sort(ids.begin(), ids.end());  // a fixed order for the random draws
  std::vector<api::Detection> out;
  const api::BackProjector back_project(pose, s);
  for (uint32_t id : ids) {
    api::Detection& d = by_instance[id];
    auto sem = semantics_.find(static_cast<int>(id));
    if (sem == semantics_.end()) continue;
    // Position and distance from the mask's depth.
    std::vector<double> xs, ys, zs, ds;
    for (size_t k = 0; k < d.pixels.size(); k += static_cast<size_t>(std::max(1, config_.stride))) {
      const int p = d.pixels[k];
      const double z = depth.data[static_cast<size_t>(p)];
      const Eigen::Vector3d q = back_project(p / w, p % w, z);
      xs.push_back(q.x());
      ys.push_back(q.y());
      zs.push_back(q.z());
      ds.push_back(z);
    }
    d.position = {Median(xs), Median(ys), Median(zs)};
    d.distance = Median(ds);
    if (config_.ideal) {  // every instance in view, as it is
      d.category = sem->second;
      d.score = 1.0f;
      out.push_back(std::move(d));
      continue;
    }
    // Recall by size and range.
    double p = config_.recall * std::min(1.0, static_cast<double>(d.pixels.size()) / std::max(1, config_.min_pixels));
    if (d.distance > config_.full_recall_range) {
      const double t = std::min(1.0, (d.distance - config_.full_recall_range) /
                                         std::max(1e-6, config_.max_range - config_.full_recall_range));
      p *= 1.0 - t * (1.0 - config_.far_recall);
    }
    const double u_detect = rng.Uniform(), u_confuse = rng.Uniform(), u_pick = rng.Uniform(), u_score = rng.Uniform();
    if (u_detect >= p) continue;
    d.category = sem->second;
    const auto& similar = SimilarCategories(d.category);
    if (!similar.empty() && u_confuse < config_.confusion) {
      d.category = similar[std::min(similar.size() - 1, static_cast<size_t>(u_pick * similar.size()))];
    }
    d.score = static_cast<float>(0.5 + 0.5 * p * (0.8 + 0.2 * u_score));
    out.push_back(std::move(d));
  }
  // False positives: a small patch of structure labelled as a random category.
  if (!config_.ideal && !structure.empty() && rng.Uniform() < config_.false_positive_rate) {
    const int p = structure[static_cast<size_t>(rng.Int(0, static_cast<int>(structure.size()) - 1))];
    api::Detection d;
    d.category = static_cast<api::ObjectCategory>(rng.Int(0, api::kNumObjectCategories - 1));
    d.score = static_cast<float>(rng.Uniform(0.3, 0.6));
    const int r0 = p / w, c0 = p % w;
    d.min_row = r0;
    d.min_col = c0;
    d.max_row = std::min(h - 1, r0 + 5);
    d.max_col = std::min(w - 1, c0 + 5);
    for (int r = d.min_row; r <= d.max_row; ++r) {
      for (int c = d.min_col; c <= d.max_col; ++c) d.pixels.push_back(r * w + c);
    }
    d.distance = depth.data[static_cast<size_t>(p)];
    d.position = api::BackProject(pose, s, r0, c0, d.distance);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace zsn::sim
