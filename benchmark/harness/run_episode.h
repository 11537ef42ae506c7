// One episode of one policy, from reset to the end, with ground-truth metrics:
// the single place an agent meets the simulator, used by the suite runner and
// by `zsonbench episodes run`.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/policies/policy.h"
#include "benchmark/metrics/metrics.h"
#include "benchmark/harness/oracles.h"
#include "benchmark/harness/target_sightings.h"
#include "benchmark/metrics/room_map_metrics.h"
#include "sim/api/types.h"
#include "sim/env/env.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"
#include "sim/perception/instance_detector.h"

namespace zsn::bench {

struct EpisodeSettings {
  std::string policy = "frontier";
  agent::Params params;
  uint64_t seed = 0;  // the agent's seed for this episode
  int max_steps = 500;
  double success_distance = kDefaultSuccessDistance;
  sim::InstanceDetectorConfig detector;  // the simulated semantic sensor's noise
  // Privileged rows only: the oracles (benchmark/harness/oracles.h) whose
  // ground truth the policy is given through Policy::Grant (the detector
  // oracle is `detector` above, ideal).
  std::vector<std::string> oracles;
  int room_score_every = 0;  // > 0: also score the policy's room map every this many steps (room_curve)
  // Observed shares of the navigable area (ascending, in (0, 1]): the first
  // step the harness's coverage reaches each, the policy's room map with a
  // prediction made then (Policy::room_map_predicted_now) is kept and scored
  // (room_at_share): the paper's EPP at a fixed observed share.
  std::vector<double> room_score_shares;
  // Called after every step with the step count and the policy (pictures of
  // the agent's maps); it must not change the episode.
  std::function<void(int step, const agent::Policy& policy)> observer;
  // The calling thread's renderers, kept between episodes (null: one made for
  // this episode); the images are the same either way.
  sim::RendererCache* renderers = nullptr;
};

// A policy's room-type map scored at one step (SUC / EPP against the truth).
struct RoomScoreAt {
  int step = 0;
  RoomMapScore score;
};

struct RoomMapAtShare {
  double share = 0.0;         // the share asked for
  double observed = 0.0;      // the coverage's share at that step (>= share)
  int step = 0;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  agent::RoomTypeMap map;     // predicted then
  RoomMapScore score;
};

// Where the steps went (issue: navigation stack), per episode.
struct EpisodeTelemetry {
  int forward_steps = 0, turn_steps = 0;  // actions taken
  agent::PolicyStats policy;              // look-arounds, replans, recoveries, frontiers chosen, first sighting
  double observed_share = 0.0;            // of the house's navigable area seen (ground truth, harness only)
  double path_after_seen = -1.0;          // m walked after the target was first detected; -1: never detected
  int rooms_before_target = -1;           // RoomsBeforeTarget (ground truth, harness only)
  std::vector<int> goals_led;             // GoalsLedToTarget of policy.goals (ground truth, harness only)
  // The target's sightings, judged by the harness (ground truth): the first
  // detection of the target category, the first on a real target instance
  // (a goal), the agent's first belief and its first belief where a real
  // target is, each with the step and the robot's geodesic distance to the
  // goal then; the path walked after each; the target-category detections by
  // what was under them; what lay where the agent stopped for its target.
  Sighting seen, true_seen, believed, true_believed;
  double path_after_true_seen = -1.0, path_after_believed = -1.0;
  int true_detections = 0, confused_detections = 0, false_detections = 0;
  TargetTruth stop_target = TargetTruth::kNone;
  bool stuck = false;                     // out of steps in one place (Stuck)
  bool has_room_map = false;              // the policy keeps a room-type map (an EAM): `room` is its final score
  RoomMapScore room;
  std::vector<std::vector<int>> confusion;  // observed cells [true type][believed type + 1] at the end
  std::vector<RoomScoreAt> room_curve;    // with EpisodeSettings::room_score_every
  std::vector<RoomMapAtShare> room_at_share;  // with EpisodeSettings::room_score_shares, the shares reached
};

struct EpisodeResult {
  EpisodeOutcome outcome;
  EpisodeMetrics metrics;
  std::string stop_reason;        // the policy's
  std::string failure;            // an exception's message; empty when the episode ran
  std::string failure_reason;     // FailureReason's name ("error: <message>" for an exception); empty for a success
  EpisodeTelemetry telemetry;
  EpisodeContext context;         // the episode's ground truth for breakdowns (house rooms, target instances, rooms between)
  double physics_s = 0.0, render_s = 0.0, detect_s = 0.0, agent_s = 0.0;
  agent::PartTimes parts;         // the agent's time by part
  std::vector<api::Pose> trajectory;  // the pose at each step, the start first
};

// Never throws for a failure inside the episode: it becomes `failure`, with
// the metrics of an episode that went nowhere (DTG = d0).
EpisodeResult RunEpisode(const std::shared_ptr<const sim::SceneModel>& scene, const sim::Episode& episode,
                         const EpisodeSettings& settings);

}  // namespace zsn::bench
