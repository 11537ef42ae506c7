#include "benchmark/harness/run_episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "benchmark/harness/coverage.h"
#include "core/error.h"
#include "sim/env/env.h"

namespace zsn::bench {
namespace {

// The target's telemetry and the failure reason, from the sightings, the
// agent's beliefs and the ground truth.
void JudgeTarget(const TargetSightings& sightings, const sim::SceneModel& scene, api::ObjectCategory target,
                 EpisodeResult& r) {
  EpisodeTelemetry& t = r.telemetry;
  const agent::PolicyStats& p = t.policy;
  auto at = [&](int step) {
    const size_t i = std::min(static_cast<size_t>(step), r.trajectory.size() - 1);
    return Sighting{step, sightings.DistanceAt(r.trajectory[i])};
  };
  t.seen = sightings.first();
  t.true_seen = sightings.first_true();
  t.path_after_true_seen = PathAfter(r.trajectory, t.true_seen.step);
  t.true_detections = sightings.true_detections();
  t.confused_detections = sightings.confused_detections();
  t.false_detections = sightings.false_detections();
  if (!p.beliefs.empty()) {
    t.believed = at(p.beliefs.front().step);
    t.path_after_believed = PathAfter(r.trajectory, t.believed.step);
  }
  for (const agent::TargetBelief& b : p.beliefs) {
    if (JudgePoint(b.position, scene, target) == TargetTruth::kTarget) {
      t.true_believed = at(b.step);
      break;
    }
  }
  if (r.outcome.called_stop && p.stopped_at_target) t.stop_target = JudgePoint(p.stop_target, scene, target);
  t.stuck = !r.outcome.called_stop && Stuck(r.trajectory);
  FailureEvidence e;
  e.success = r.metrics.success;
  e.called_stop = r.outcome.called_stop;
  e.stop_target = t.stop_target;
  e.truly_seen = t.true_seen.step >= 0;
  e.believed_true = t.true_believed.step >= 0;
  e.approaching_true = p.approaching_at_end && JudgePoint(p.end_target, scene, target) == TargetTruth::kTarget;
  e.stuck = t.stuck;
  r.failure_reason = std::string(FailureReason(e));
}

}  // namespace

EpisodeResult RunEpisode(const std::shared_ptr<const sim::SceneModel>& scene, const sim::Episode& episode,
                         const EpisodeSettings& settings) {
  EpisodeResult r;
  r.outcome.d0 = episode.d0;
  r.context = DescribeEpisode(*scene, episode);  // the episode's, whatever happens in it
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
    if (const agent::Privileged truth = PrivilegedTruth(settings.oracles, *scene);
        truth.rooms != agent::Privileged::Rooms::kNone && !policy->Grant(truth)) {
      throw Error("policy " + settings.policy + " cannot take the room oracle (it keeps no room map)");
    }
    agent::Task task;
    task.target = episode.target;
    task.sensor = ec.sensor;
    task.seed = settings.seed;
    CoverageTracker coverage(scene->nav());
    const sim::NavGrid& nav = scene->nav();
    const RoomTruth truth{nav.room_type(), Eigen::Vector2d(nav.spec().origin.x(), nav.spec().origin.y()), nav.spec().cell};
    agent::RoomTypeMap room_map;
    TargetSightings sightings(*scene, episode.target);
    sightings.Observe(o, env.instance());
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
      sightings.Observe(o, env.instance());
      coverage.Add(o, ec.sensor);
      r.trajectory.push_back(o.pose);
      if (settings.observer) settings.observer(env.steps(), *policy);
      if (settings.room_score_every > 0 && env.steps() % settings.room_score_every == 0 && policy->room_map(&room_map)) {
        r.telemetry.room_curve.push_back({env.steps(), ScoreRoomMap(room_map, truth)});
      }
      const size_t next_share = r.telemetry.room_at_share.size();
      if (next_share < settings.room_score_shares.size() &&
          coverage.observed_share() >= settings.room_score_shares[next_share]) {
        // Every share reached at this step is scored on the same map.
        RoomMapAtShare at;
        at.observed = coverage.observed_share();
        at.step = env.steps();
        // Where the policy last observed (its map has not seen this step's frame yet).
        const api::Pose& seen_from = r.trajectory[r.trajectory.size() - 2];
        at.robot = Eigen::Vector2d(seen_from.x, seen_from.y);
        if (policy->room_map_predicted_now(&at.map)) {
          at.score = ScoreRoomMap(at.map, truth);
          for (size_t k = next_share; k < settings.room_score_shares.size() &&
                                      at.observed >= settings.room_score_shares[k]; ++k) {
            at.share = settings.room_score_shares[k];
            r.telemetry.room_at_share.push_back(at);
          }
        }
      }
    }
    if (policy->room_map(&room_map)) {
      r.telemetry.has_room_map = true;
      r.telemetry.room = ScoreRoomMap(room_map, truth, &r.telemetry.confusion);
    }
    r.telemetry.policy = policy->stats();
    r.telemetry.observed_share = coverage.observed_share();
    r.telemetry.path_after_seen = PathAfter(r.trajectory, r.telemetry.policy.target_first_seen_step);
    r.telemetry.rooms_before_target = RoomsBeforeTarget(*scene, episode, r.trajectory);
    r.telemetry.goals_led = GoalsLedToTarget(*scene, episode, r.trajectory, r.telemetry.policy.goals);
    // Past the record's cap (agent::kMaxGoalChoices) the last recorded goal's window is not its own.
    if (r.telemetry.policy.frontiers_chosen > static_cast<int>(r.telemetry.goals_led.size()) &&
        !r.telemetry.goals_led.empty()) {
      r.telemetry.goals_led.back() = -1;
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
    JudgeTarget(sightings, *scene, episode.target, r);
  } catch (const std::exception& e) {
    r.failure = e.what();
    r.failure_reason = "error: " + r.failure;
    r.metrics = EpisodeMetrics{};
    r.metrics.dtg = r.outcome.d0;
  }
  return r;
}

}  // namespace zsn::bench
