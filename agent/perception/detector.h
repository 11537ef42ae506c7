// Object detection on the agent's side. A Detector turns one observation into
// detections: category, score, pixel mask, and a 3D position from depth and
// pose. The default reads the simulator's instance-id image (the oracle semantic
// sensor: instance id -> category, as Habitat's semantic sensor gives) through a
// seeded noise model: recall that falls with pixel count and distance, false
// positives, and confusion between similar categories. A real zero-shot
// detector (GLIP and the like) plugs in behind the same interface.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/api/taxonomy.h"
#include "sim/api/types.h"

namespace zsn::agent {

struct Detection {
  api::ObjectCategory category = api::ObjectCategory::kChair;
  float score = 1.0f;
  std::vector<int> pixels;               // row * width + col
  int min_row = 0, min_col = 0, max_row = 0, max_col = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // plan frame, the median of the mask's points
  double distance = 0.0;                 // median depth of the mask, m
};

class Detector {
 public:
  virtual ~Detector() = default;
  // A new episode: the semantic table of the scene (instance id -> category, the
  // oracle sensor's labels) and the episode's noise seed.
  virtual void Reset(const std::map<int, api::ObjectCategory>& semantics, uint64_t seed) = 0;
  virtual std::vector<Detection> Detect(const api::Observation& observation, const api::SensorSpec& sensor) = 0;
};

struct InstanceDetectorConfig {
  double recall = 0.95;           // at full size and close range
  int min_pixels = 20;            // smaller masks are detected with recall * pixels / min_pixels
  double full_recall_range = 2.5; // m: recall falls linearly beyond this ...
  double max_range = 5.0;         // ... to far_recall at max_range
  double far_recall = 0.4;
  double false_positive_rate = 0.02;  // hallucinated detections per frame
  double confusion = 0.05;        // probability a detection takes a similar category
  int stride = 2;                 // pixels sampled for positions (every stride-th row and column)
};

class InstanceDetector final : public Detector {
 public:
  static std::unique_ptr<InstanceDetector> Make(const InstanceDetectorConfig& config = {});
  void Reset(const std::map<int, api::ObjectCategory>& semantics, uint64_t seed) override;
  std::vector<Detection> Detect(const api::Observation& observation, const api::SensorSpec& sensor) override;
  const InstanceDetectorConfig& config() const { return config_; }

 private:
  explicit InstanceDetector(const InstanceDetectorConfig& config) : config_(config) {}
  InstanceDetectorConfig config_;
  std::map<int, api::ObjectCategory> semantics_;
  uint64_t seed_ = 0;
};

// A scripted fake for tests: returns the detections its script gives for a step.
class ScriptedDetector final : public Detector {
 public:
  using Script = std::function<std::vector<Detection>(int step)>;
  explicit ScriptedDetector(Script script) : script_(std::move(script)) {}
  void Reset(const std::map<int, api::ObjectCategory>&, uint64_t) override {}
  std::vector<Detection> Detect(const api::Observation& observation, const api::SensorSpec&) override {
    return script_(observation.step);
  }

 private:
  Script script_;
};

// Categories a detector may mistake a category for.
const std::vector<api::ObjectCategory>& SimilarCategories(api::ObjectCategory category);

// The plan-frame point seen at pixel (row, col) with depth z (metres along the axis).
Eigen::Vector3d BackProject(const api::Pose& pose, const api::SensorSpec& sensor, int row, int col, double z);

}  // namespace zsn::agent
