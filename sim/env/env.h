// One episode's simulation: Reset(episode) -> Observation, Step(action) ->
// Observation. The observation holds RGB, depth, the pose (noiseless GPS +
// compass), the step count, the collided flag and the simulated detector's
// detections; the agent gets nothing else from the scene. The instance-id
// image the detector reads stays on the simulator's side (instance()). One Env per worker thread (it owns a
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

// The renderer one worker keeps between its episodes in one house: making
// one costs a GL context, llvmpipe's JIT of the shaders and the mesh's upload
// (about 55 ms, the time of 20-25 frames), so a worker pays it once per house
// instead of once per episode. A renderer is a function of the mesh, its
// config and the pose (every frame clears every target), so the images are
// the same as a fresh one's. Holds one renderer, for the last house and
// config given back; one cache per thread (renderers are not shared).
class RendererCache {
 public:
  // The held renderer if it was made for this scene and config, else a new one.
  std::unique_ptr<Renderer> Take(const std::shared_ptr<const SceneModel>& scene, const RendererConfig& config);
  void GiveBack(const std::shared_ptr<const SceneModel>& scene, std::unique_ptr<Renderer> renderer);
  size_t made() const { return made_; }  // renderers made by Take

 private:
  std::weak_ptr<const SceneModel> scene_;  // expired when the house was dropped: a new one at its address is not it
  std::unique_ptr<Renderer> renderer_;
  size_t made_ = 0;
};

class Env {
 public:
  // `renderers`, if given, lends the renderer and gets it back when the Env
  // is destroyed (it must outlive the Env).
  Env(std::shared_ptr<const SceneModel> scene, const EnvConfig& config, RendererCache* renderers = nullptr);
  ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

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
  // The last frame's instance-id image (0 = structure or nothing): the
  // simulator's ground truth, for the harness's judging of detections and
  // for pictures; the observations never carry it.
  const api::Image<uint32_t>& instance() const { return frame_.instance; }

 private:
  api::Observation Observe(bool collided);
  std::shared_ptr<const SceneModel> scene_;
  EnvConfig config_;
  RendererCache* renderers_ = nullptr;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<RobotWorld> world_;
  std::unique_ptr<InstanceDetector> detector_;
  Frame frame_;  // the last render (its rgb and depth moved into the observation)
  Episode episode_;
  bool done_ = true, called_stop_ = false;
  int steps_ = 0, collisions_ = 0;
  double path_length_ = 0.0;
  std::vector<api::Pose> trajectory_;
  EnvTiming timing_;
};

}  // namespace zsn::sim
