#include "benchmark/harness/run_episode.h"

#include <chrono>
#include <cmath>
#include <exception>

#include "benchmark/harness/coverage.h"
#include "sim/env/env.h"

namespace zsn::bench {

EpisodeResult RunEpisode(const std::shared_ptr<const sim::SceneModel>& scene, const sim::Episode& episode,
                         const EpisodeSettings& settings) {
  EpisodeResult r;
  r.outcome.d0 = episode.d0;
  try {
    // d0 by today's geodesic (the episode file's may be of another build); the file's where today's is not finite
    // (the start off the grid, the target absent or unreachable).
    const double d0 = scene->nav().GeodesicToCategory(episode.start.x, episode.start.y, episode.target);
    if (std::isfinite(d0)) r.outcome.d0 = d0;
    sim::EnvConfig ec;
    ec.max_steps = settings.max_steps;
    ec.detector = settings.detector;
    sim::Env env(scene, ec, settings.renderers);
    api::Observation o = env.Reset(episode, settings.seed ^ 0x6a09e667f3bcc909ULL);
    auto policy = agent::PolicyRegistry::Default().Make(settings.policy, settings.params);
    agent::Task task;
    task.target = episode.target;
    task.sensor = ec.sensor;
    task.seed = settings.seed;
    CoverageTracker coverage(scene->nav());
    const sim::NavGrid& nav = scene->nav();
    const RoomTruth truth{nav.room_type(), Eigen::Vector2d(nav.spec().origin.x(), nav.spec().origin.y()), nav.spec().cell};
    agent::RoomTypeMap room_map;
    coverage.Add(o, ec.sensor);
    r.trajectory.push_back(o.pose);
    const auto t0 = std::chrono::steady_clock::now();
    policy->Reset(task, o);
    r.agent_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    while (!env.done()) {
      const auto t = std::chrono::steady_clock::now();
      const api::Action a = policy->Act(o);
      r.agent_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
      r.telemetry.forward_steps += a == api::Action::kMoveForward;
      r.telemetry.turn_steps += a == api::Action::kTurnLeft || a == api::Action::kTurnRight;
      o = env.Step(a);
      coverage.Add(o, ec.sensor);
      r.trajectory.push_back(o.pose);
      if (settings.observer) settings.observer(env.steps(), *policy);
      if (settings.room_score_every > 0 && env.steps() % settings.room_score_every == 0 && policy->room_map(&room_map)) {
        r.telemetry.room_curve.push_back({env.steps(), ScoreRoomMap(room_map, truth)});
      }
    }
    if (policy->room_map(&room_map)) {
      r.telemetry.has_room_map = true;
      r.telemetry.room = ScoreRoomMap(room_map, truth, &r.telemetry.confusion);
    }
    r.telemetry.policy = policy->stats();
    r.telemetry.observed_share = coverage.observed_share();
    if (const int seen = r.telemetry.policy.target_first_seen_step; seen >= 0) {
      double after = 0.0;
      for (size_t i = static_cast<size_t>(seen) + 1; i < r.trajectory.size(); ++i) {
        after += std::hypot(r.trajectory[i].x - r.trajectory[i - 1].x, r.trajectory[i].y - r.trajectory[i - 1].y);
      }
      r.telemetry.path_after_seen = after;
    }
    r.outcome.called_stop = env.called_stop();
    r.outcome.final_distance = scene->nav().GeodesicToCategory(o.pose.x, o.pose.y, episode.target);
    r.outcome.path_length = env.path_length();
    r.outcome.steps = env.steps();
    r.outcome.collisions = env.collisions();
    r.stop_reason = policy->stop_reason();
    r.physics_s = env.timing().physics;
    r.render_s = env.timing().render;
    r.detect_s = env.timing().detect;
    r.parts = policy->part_times();
    const double measured = r.parts.perception + r.parts.mapping + r.parts.planning + r.parts.eam + r.parts.reasoning;
    if (measured == 0.0) r.parts.planning = r.agent_s;  // a policy that does not split its time
    r.metrics = ComputeMetrics(r.outcome, settings.success_distance);
  } catch (const std::exception& e) {
    r.failure = e.what();
    r.metrics = EpisodeMetrics{};
    r.metrics.dtg = r.outcome.d0;
  }
  return r;
}

}  // namespace zsn::bench
