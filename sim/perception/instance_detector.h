// The simulated semantic sensor: detections from the rendered instance-id
// image and the scene's labels (instance id -> category, as Habitat's semantic
// sensor gives), through a seeded noise model: recall that falls with pixel
// count and distance, false positives, and confusion between similar
// categories. It runs on the simulator's side (Env), so an agent gets only the
// detections in its Observation, never the scene's label map.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/taxonomy.h"
#include "sim/api/types.h"

namespace zsn::sim {

struct InstanceDetectorConfig {
  double recall = 0.95;           // at full size and close range
  int min_pixels = 20;            // smaller masks are detected with recall * pixels / min_pixels
  double full_recall_range = 2.5; // m: recall falls linearly beyond this ...
  double max_range = 5.0;         // ... to far_recall at max_range
  double far_recall = 0.4;
  double false_positive_rate = 0.02;  // hallucinated detections per frame
  double confusion = 0.05;        // probability a detection takes a similar category
  int stride = 2;                 // pixels sampled for positions (every stride-th row and column)
  // A perfect detector (privileged: the oracle-detector rows): every labelled
  // instance in view, whatever its size or range, its true category, its whole
  // mask, score 1; no false positives, no confusions. The numbers above are
  // not used.
  bool ideal = false;
  bool operator==(const InstanceDetectorConfig& o) const {
    return recall == o.recall && min_pixels == o.min_pixels && full_recall_range == o.full_recall_range &&
           max_range == o.max_range && far_recall == o.far_recall && false_positive_rate == o.false_positive_rate &&
           confusion == o.confusion && stride == o.stride && ideal == o.ideal;
  }
};

// The named detector settings a suite may pick (`detector = "NAME"`):
//   default          the config above: a closed-set detector tuned to the
//                    simulator's classes (recall 0.95 near, 0.4 at 5 m; a
//                    false positive in 2% of frames; 5% confusions);
//   open-vocabulary  what a zero-shot open-vocabulary detector (GLIP or
//                    Grounding DINO prompted with category names, as the
//                    paper's and ESC's agents use) does in cluttered indoor
//                    frames: lower recall (0.8 near, 0.25 at 5 m; masks under
//                    40 pixels found less often), a false positive in 15% of
//                    frames, 15% confusions with similar categories;
//   ideal            the perfect detector (ideal = true): privileged.
// nullopt for another name.
std::optional<InstanceDetectorConfig> DetectorPreset(const std::string& name);
// The preset names, in that order.
const std::vector<std::string>& DetectorPresetNames();

class InstanceDetector {
 public:
  static std::unique_ptr<InstanceDetector> Make(const InstanceDetectorConfig& config = {});
  // A new episode: the scene's labels and the episode's noise seed.
  void Reset(const std::map<int, api::ObjectCategory>& semantics, uint64_t seed);
  // The detections of the frame rendered at `pose` on episode step `step`
  // (the step seeds the frame's noise): from its instance ids and depth.
  std::vector<api::Detection> Detect(const api::Image<uint32_t>& instance, const api::Image<float>& depth,
                                     const api::Pose& pose, int step, const api::SensorSpec& sensor) const;
  const InstanceDetectorConfig& config() const { return config_; }

 private:
  explicit InstanceDetector(const InstanceDetectorConfig& config) : config_(config) {}
  InstanceDetectorConfig config_;
  std::map<int, api::ObjectCategory> semantics_;
  uint64_t seed_ = 0;
};

// Categories the detector may mistake a category for.
const std::vector<api::ObjectCategory>& SimilarCategories(api::ObjectCategory category);

}  // namespace zsn::sim
