#include "agent/policies/frontier_policy.h"

#include <chrono>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "agent/mapping/frontiers.h"
#include "agent/mapping/object_map.h"
#include "agent/mapping/occupancy_map.h"
#include "agent/perception/detector.h"
#include "agent/planning/path_follower.h"
#include "agent/planning/path_planner.h"
#include "sim/api/rng.h"

namespace zsn::agent {
namespace {

class FrontierPolicy final : public Policy {
 public:
  explicit FrontierPolicy(const FrontierPolicyConfig& c) : config_(c), rng_(0) {
    InstanceDetectorConfig dc;
    dc.recall = c.detector_recall;
    dc.false_positive_rate = c.detector_false_positives;
    dc.confusion = c.detector_confusion;
    detector_ = InstanceDetector::Make(dc);
  }

  void Reset(const Task& task, const api::Observation& first) override {
    task_ = task;
    rng_ = Rng(task.seed ^ 0x51ed270b27f4a1c3ULL);
    detector_->Reset(task.semantics, task.seed);
    map_ = std::make_unique<OccupancyMap>(first.pose);
    objects_ = ObjectMap();
    follower_ = PathFollower();
    goal_.reset();
    chasing_target_ = false;
    spent_.clear();
    plans_ = 0;
    looked_again_ = 0;
    steps_since_plan_ = 0;
    spins_left_ = config_.initial_spin;
    last_action_ = api::Action::kStop;
    stop_reason_.clear();
    times_ = {};
    Observe(first);
  }

  api::Action Act(const api::Observation& o) override {
    const auto t0 = Clock::now();
    const double before = times_.perception + times_.mapping;
    last_action_ = Decide(o);
    times_.planning += Seconds(t0) - (times_.perception + times_.mapping - before);
    return last_action_;
  }

  std::string stop_reason() const override { return stop_reason_; }
  PartTimes part_times() const override { return times_; }

 private:
  static constexpr double kRobotRadius = 0.18;
  static constexpr int kLookAgain = 3;
  static constexpr double kSqueeze = 0.6;  // m
  static constexpr double kSpentRadius = 0.5;  // m: frontiers with a waypoint this near a spent one are skipped

  api::Action Decide(const api::Observation& o) {
    if (o.step > 0) Observe(o);
    // Target believed: head for it, stop within reach.
    if (const ObjectHypothesis* t = objects_.Best(task_.target, config_.min_confidence, config_.min_share)) {
      const Eigen::Vector2d here(o.pose.x, o.pose.y);
      if ((t->position.head<2>() - here).norm() < config_.stop_distance) {
        stop_reason_ = "target reached";
        return api::Action::kStop;
      }
      if (!chasing_target_ || (t->position.head<2>() - goal_target_).norm() > 0.3) {
        chasing_target_ = true;
        goal_target_ = t->position.head<2>();
        goal_.reset();
      }
    }
    if (spins_left_ > 0 && !chasing_target_) {
      --spins_left_;
      return api::Action::kTurnLeft;
    }
    if (!goal_ || follower_.needs_replan() || ++steps_since_plan_ >= config_.replan_every) {
      if (!PlanOrExplore(o.pose)) return StopOrLookAgain();
    }
    std::optional<api::Action> a = follower_.Next(o.pose, o.collided);
    if (!a) {
      // Reached the waypoint: pick the next goal now. A frontier still there
      // once its waypoint is reached cannot be seen from it: not chosen again.
      if (!chasing_target_ && goal_) spent_.push_back(*goal_);
      goal_.reset();
      if (!PlanOrExplore(o.pose)) return StopOrLookAgain();
      a = follower_.Next(o.pose, false);
      if (!a) return api::Action::kTurnLeft;
    }
    return *a;
  }

  using Clock = std::chrono::steady_clock;
  static double Seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  }

  void Observe(const api::Observation& o) {
    auto t = Clock::now();
    std::vector<Detection> detections = detector_->Detect(o, task_.sensor);
    times_.perception += Seconds(t);
    t = Clock::now();
    map_->Integrate(o, task_.sensor);
    map_->MarkVisited(o.pose);
    if (o.collided && last_action_ == api::Action::kMoveForward) map_->MarkBump(o.pose, kRobotRadius);
    objects_.Add(detections, o.step);
    times_.mapping += Seconds(t);
  }

  // Nothing to go to: look around once more (a full turn in place can show
  // the way out of a corner the map has closed), at most kLookAgain times an
  // episode; then stop.
  api::Action StopOrLookAgain() {
    if (looked_again_ < kLookAgain) {
      ++looked_again_;
      spins_left_ = 11;
      goal_.reset();
      return api::Action::kTurnLeft;
    }
    return api::Action::kStop;
  }

  // A path to the target, or, when it cannot be reached on the map yet, to a
  // frontier; false (with the reason) when neither is possible. Each is tried
  // on the map inflated by the robot's radius, then, when the robot is boxed
  // in on it (obstacle cells are coarse, bumps add more), with half the radius
  // within kSqueeze of the robot: a way out of the corner, while collisions
  // mark what really blocks.
  bool PlanOrExplore(const api::Pose& pose) {
    for (bool squeeze : {false, true}) {
      if (Plan(pose, squeeze)) return true;
    }
    if (chasing_target_) {
      chasing_target_ = false;  // explore on; the target is chased again when it is believed next step
      for (bool squeeze : {false, true}) {
        if (Plan(pose, squeeze)) return true;
      }
      stop_reason_ = "target unreachable and " + no_plan_reason_;
      return false;
    }
    stop_reason_ = no_plan_reason_;
    return false;
  }

  cv::Mat TraversableMask(const api::Pose& pose, bool squeeze) const {
    cv::Mat t = Traversable(*map_, kRobotRadius);
    if (squeeze) {
      cv::Mat near = cv::Mat::zeros(t.size(), CV_8U);
      const double r = map_->config().resolution;
      cv::circle(near, map_->ToCell(pose.x, pose.y), static_cast<int>(std::lround(kSqueeze / r)), cv::Scalar(255), -1);
      t |= Traversable(*map_, 0.5 * kRobotRadius) & near;
    }
    return t;
  }

  // A goal and a path to it: the target's nearest reachable cell, or a frontier.
  bool Plan(const api::Pose& pose, bool squeeze) {
    steps_since_plan_ = 0;
    const cv::Mat traversable = TraversableMask(pose, squeeze);
    const Eigen::Vector2d here(pose.x, pose.y);
    std::vector<Eigen::Vector2d> candidates;
    if (chasing_target_) {
      // Traversable cells near the target, nearest first.
      const cv::Point c = map_->ToCell(goal_target_.x(), goal_target_.y());
      std::vector<std::pair<double, cv::Point>> near;
      const int reach = static_cast<int>(std::ceil(1.2 / map_->config().resolution));
      for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
          const cv::Point q(c.x + dx, c.y + dy);
          if (map_->InBounds(q) && traversable.at<uint8_t>(q)) near.push_back({std::hypot(dx, dy), q});
        }
      }
      std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
        return a.first < b.first || (a.first == b.first && (a.second.y < b.second.y || (a.second.y == b.second.y && a.second.x < b.second.x)));
      });
      for (size_t i = 0; i < near.size() && i < 5; ++i) candidates.push_back(map_->Center(near[i].second));
      if (candidates.empty()) chasing_target_ = false;  // not reachable from what is known: keep exploring
    }
    if (!chasing_target_) {
      std::vector<Frontier> all = FindFrontiers(map_->frame(), traversable, pose), frontiers;
      for (Frontier& f : all) {
        bool spent = false;
        for (const Eigen::Vector2d& p : spent_) spent |= (f.waypoint - p).norm() < kSpentRadius;
        if (!spent) frontiers.push_back(std::move(f));
      }
      if (frontiers.empty()) {
        no_plan_reason_ = all.empty() ? "no frontiers left" : "no frontier left that could be seen from its waypoint";
        return false;
      }
      if (config_.choice == FrontierChoice::kRandom) {
        const size_t k = static_cast<size_t>(rng_.Int(0, static_cast<int>(frontiers.size()) - 1));
        std::swap(frontiers[0], frontiers[k]);
      }
      for (const Frontier& f : frontiers) candidates.push_back(f.waypoint);
    }
    // The robot's own cell may be just off the traversable set (near a wall): start from the nearest.
    Eigen::Vector2d start = here;
    {
      const cv::Point s = map_->ToCell(here.x(), here.y());
      if (!map_->InBounds(s) || !traversable.at<uint8_t>(s)) {
        double best = std::numeric_limits<double>::infinity();
        const int reach = 5;
        for (int dy = -reach; dy <= reach; ++dy) {
          for (int dx = -reach; dx <= reach; ++dx) {
            const cv::Point q(s.x + dx, s.y + dy);
            if (map_->InBounds(q) && traversable.at<uint8_t>(q) && std::hypot(dx, dy) < best) {
              best = std::hypot(dx, dy);
              start = map_->Center(q);
            }
          }
        }
      }
    }
    for (size_t i = 0; i < candidates.size() && i < 6; ++i) {
      const PlanResult r = PlanPath(traversable, map_->origin(), start, candidates[i], task_.seed + plans_++);
      if (!r.ok) {
        if (!chasing_target_ && squeeze) spent_.push_back(candidates[i]);  // not even squeezing out
        continue;
      }
      std::vector<Eigen::Vector2d> path = r.path;
      path.front() = here;
      follower_.SetPath(path);
      goal_ = candidates[i];
      return true;
    }
    no_plan_reason_ = "no path to any frontier";
    return false;
  }

  FrontierPolicyConfig config_;
  Task task_;
  Rng rng_;
  std::unique_ptr<InstanceDetector> detector_;
  std::unique_ptr<OccupancyMap> map_;
  ObjectMap objects_;
  PathFollower follower_;
  std::optional<Eigen::Vector2d> goal_;
  Eigen::Vector2d goal_target_ = Eigen::Vector2d::Zero();
  bool chasing_target_ = false;
  api::Action last_action_ = api::Action::kStop;
  int steps_since_plan_ = 0;
  int spins_left_ = 0;
  uint64_t plans_ = 0;
  int looked_again_ = 0;
  std::vector<Eigen::Vector2d> spent_;  // waypoints reached, or with no path to them
  std::string stop_reason_, no_plan_reason_;
  PartTimes times_;
};

const std::vector<ParamSpec>& FrontierParams() {
  static const std::vector<ParamSpec> p = {
      {"stop_distance", 0.6, "m from the detected target's estimated position at which to stop"},
      {"min_confidence", 1.5, "summed detection scores before the target is believed"},
      {"min_share", 0.5, "share of the detections around a hypothesis that must name the target"},
      {"replan_every", 10, "steps between replans"},
      {"initial_spin", 12, "30-degree turns in place at the start"},
      {"detector_recall", 0.95, "recall of the noisy instance detector"},
      {"detector_false_positives", 0.02, "hallucinated detections per frame"},
      {"detector_confusion", 0.05, "probability of a similar category"},
  };
  return p;
}

FrontierPolicyConfig ConfigFrom(const Params& params, FrontierChoice choice) {
  const auto& spec = FrontierParams();
  FrontierPolicyConfig c;
  c.choice = choice;
  c.stop_distance = Param(params, spec, "stop_distance");
  c.min_confidence = Param(params, spec, "min_confidence");
  c.min_share = Param(params, spec, "min_share");
  c.replan_every = static_cast<int>(Param(params, spec, "replan_every"));
  c.initial_spin = static_cast<int>(Param(params, spec, "initial_spin"));
  c.detector_recall = Param(params, spec, "detector_recall");
  c.detector_false_positives = Param(params, spec, "detector_false_positives");
  c.detector_confusion = Param(params, spec, "detector_confusion");
  return c;
}

}  // namespace

std::unique_ptr<Policy> MakeFrontierPolicy(const FrontierPolicyConfig& config) {
  return std::make_unique<FrontierPolicy>(config);
}

void RegisterFrontierPolicies(PolicyRegistry& registry) {
  registry.Add({"frontier", "nearest frontier by path length (Yamauchi 1997); go to the target once detected",
                FrontierParams(),
                [](const Params& p) { return MakeFrontierPolicy(ConfigFrom(p, FrontierChoice::kNearest)); }});
  registry.Add({"random", "a random frontier each time; go to the target once detected", FrontierParams(),
                [](const Params& p) { return MakeFrontierPolicy(ConfigFrom(p, FrontierChoice::kRandom)); }});
}

}  // namespace zsn::agent
