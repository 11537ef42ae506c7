#include "sim/env/env.h"

#include <cmath>
#include <map>

#include "core/error.h"

namespace zsn::sim {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

std::unique_ptr<Renderer> RendererCache::Take(const std::shared_ptr<const SceneModel>& scene,
                                              const RendererConfig& config) {
  ZSN_CHECK(scene != nullptr);
  std::unique_ptr<Renderer> held = std::move(renderer_);
  const std::shared_ptr<const SceneModel> last = scene_.lock();
  scene_.reset();
  if (held && last == scene && held->config() == config) return held;
  held.reset();  // its context goes before the new one is made
  ++made_;
  return Renderer::Make(scene->mesh(), config);
}

void RendererCache::GiveBack(const std::shared_ptr<const SceneModel>& scene, std::unique_ptr<Renderer> renderer) {
  renderer_ = std::move(renderer);
  scene_ = scene;
}

Env::Env(std::shared_ptr<const SceneModel> scene, const EnvConfig& config, RendererCache* renderers)
    : scene_(std::move(scene)), config_(config), renderers_(renderers) {
  ZSN_CHECK(scene_ != nullptr);
  RendererConfig rc;
  rc.sensor = config.sensor;
  renderer_ = renderers_ ? renderers_->Take(scene_, rc) : Renderer::Make(scene_->mesh(), rc);
  world_ = RobotWorld::Make(scene_->mesh(), scene_->layout(), config.robot);
  if (config.detect) detector_ = InstanceDetector::Make(config.detector);
}

Env::~Env() {
  if (renderers_ && renderer_) renderers_->GiveBack(scene_, std::move(renderer_));
}

api::Observation Env::Reset(const Episode& episode, uint64_t sensor_seed) {
  if (!scene_->nav().Navigable(episode.start.x, episode.start.y)) {
    throw Error(scene_->path() + ": episode " + episode.id + ": start (" + std::to_string(episode.start.x) + ", " +
                std::to_string(episode.start.y) + ") is not on the navigable area");
  }
  episode_ = episode;
  world_->Reset(episode.start);
  done_ = false;
  called_stop_ = false;
  steps_ = 0;
  collisions_ = 0;
  path_length_ = 0.0;
  timing_ = {};
  trajectory_ = {world_->pose()};
  if (detector_) {
    std::map<int, api::ObjectCategory> semantics;
    for (const scenes::ObjectInstance& obj : scene_->layout().objects) semantics[obj.id] = obj.category;
    detector_->Reset(semantics, sensor_seed);
  }
  return Observe(false);
}

api::Observation Env::Step(api::Action action) {
  const int a = static_cast<int>(action);
  if (a < 0 || a > static_cast<int>(api::Action::kTurnRight)) {
    throw Error("Env::Step: unknown action " + std::to_string(a));
  }
  if (done_) throw Error("Env::Step: the episode is over (stop was called or the step budget is spent)");
  ++steps_;
  bool collided = false;
  if (action == api::Action::kStop) {
    called_stop_ = true;
    done_ = true;
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    const api::Pose before = world_->pose();
    const StepResult r = world_->Act(action);
    timing_.physics += Seconds(t0);
    const api::Pose after = world_->pose();
    path_length_ += std::hypot(after.x - before.x, after.y - before.y);
    collided = r.collided;
    collisions_ += collided;
    trajectory_.push_back(after);
  }
  if (steps_ >= config_.max_steps) done_ = true;
  return Observe(collided);
}

api::Observation Env::Observe(bool collided) {
  const auto t0 = std::chrono::steady_clock::now();
  renderer_->Render(world_->pose(), &frame_);
  timing_.render += Seconds(t0);
  api::Observation obs;
  obs.pose = world_->pose();
  obs.step = steps_;
  obs.collided = collided;
  if (detector_) {
    const auto t1 = std::chrono::steady_clock::now();
    obs.detections = detector_->Detect(frame_.instance, frame_.depth, obs.pose, obs.step, config_.sensor);
    timing_.detect += Seconds(t1);
  }
  // The robot's images go to the agent; the instance ids stay here.
  obs.rgb = std::move(frame_.rgb);
  obs.depth = std::move(frame_.depth);
  return obs;
}

}  // namespace zsn::sim
