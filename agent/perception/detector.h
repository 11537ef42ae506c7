// Object detection on the agent's side. A Detector turns one observation into
// detections (category, score, pixel mask, box, a 3D position from depth and
// pose). The default, ObservationDetector, passes on the detections the
// simulator's sensor put in the observation (sim/perception: the noisy
// instance detector); the agent never holds the scene's labels. A detector
// that runs on the pixels (GLIP and the like) plugs in behind the same
// interface, and ScriptedDetector is the fake for tests.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/taxonomy.h"
#include "sim/api/types.h"

namespace zsn::agent {

using Detection = api::Detection;
using api::BackProject;

class Detector {
 public:
  virtual ~Detector() = default;
  // A new episode, with the agent's seed (for detectors that draw at random).
  virtual void Reset(uint64_t /*seed*/) {}
  virtual std::vector<Detection> Detect(const api::Observation& observation, const api::SensorSpec& sensor) = 0;
};

// The simulator's detections, as the observation carries them.
class ObservationDetector final : public Detector {
 public:
  std::vector<Detection> Detect(const api::Observation& observation, const api::SensorSpec&) override {
    return observation.detections;
  }
};

// A scripted fake for tests: returns the detections its script gives for a step.
class ScriptedDetector final : public Detector {
 public:
  using Script = std::function<std::vector<Detection>(int step)>;
  explicit ScriptedDetector(Script script) : script_(std::move(script)) {}
  std::vector<Detection> Detect(const api::Observation& observation, const api::SensorSpec&) override {
    return script_(observation.step);
  }

 private:
  Script script_;
};

}  // namespace zsn::agent
