// One episode's simulation: Reset(episode) -> Observation, Step(action) ->
// Observation. The observation holds RGB, depth, the instance-id image, the
// pose (noiseless GPS + compass), the step count and the collided flag; the
// agent gets nothing else from the scene. One Env per worker thread (it owns a
// renderer and a physics world); the SceneModel is shared.
#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "sim/api/types.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"
#include "sim/perception/instance_detector.h"
#include "sim/physics/robot_world.h"
#include "sim/render/renderer.h"

namespace zsn::sim {

struct EnvConfig {
  api::SensorSpec sensor;
  RobotConfig robot;
  int max_steps = 500;
  bool detect = true;               // run the semantic sensor (Observation::detections)
  InstanceDetectorConfig detector;  // its noise model
};

// Where the time goes, summed over the episode (seconds).
struct EnvTiming {
  double physics = 0.0;
  double render = 0.0;
  double detect = 0.0;  // the simulated semantic sensor
};

class Env {
 public:
  Env(std::shared_ptr<const SceneModel> scene, const EnvConfig& config);

  // Throws zsn::Error when the start is not on the navigable area.
  // `sensor_seed` seeds the detector's noise for this episode.
  api::Observation Reset(const Episode& episode, uint64_t sensor_seed = 0);
  // Throws zsn::Error for an action outside the enum, or after the episode ended.
  api::Observation Step(api::Action action);

  bool done() const { return done_; }
  bool called_stop() const { return called_stop_; }
  int steps() const { return steps_; }
  int collisions() const { return collisions_; }
  double path_length() const { return path_length_; }  // sum of per-step displacements
  const std::vector<api::Pose>& trajectory() const { return trajectory_; }
  const Episode& episode() const { return episode_; }
  const SceneModel& scene() const { return *scene_; }
  const EnvTiming& timing() const { return timing_; }

 private:
  api::Observation Observe(bool collided);
  std::shared_ptr<const SceneModel> scene_;
  EnvConfig config_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<RobotWorld> world_;
  std::unique_ptr<InstanceDetector> detector_;
  Episode episode_;
  bool done_ = true, called_stop_ = false;
  int steps_ = 0, collisions_ = 0;
  double path_length_ = 0.0;
  std::vector<api::Pose> trajectory_;
  EnvTiming timing_;
};

}  // namespace zsn::sim
