#include "agent/policies/navigation_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "agent/eam/eam.h"
#include "agent/mapping/frontiers.h"
#include "agent/mapping/object_map.h"
#include "agent/mapping/occupancy_map.h"
#include "agent/planning/grid_planner.h"
#include "agent/planning/path_planner.h"
#include "agent/planning/field_follower.h"
#include "agent/policies/frontier_policy.h"
#include "core/error.h"
#include "core/grid_search.h"
#include "core/log.h"
#include "core/rng.h"

namespace zsn::agent {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// What one plan step knows: the map cropped to what is known, its traversable
// cells and the grid search from the robot.
struct PlanView {
  MapFrame frame;
  cv::Mat traversable;
  cv::Mat steppable;  // where a step may end: free or trail, half the robot radius from obstacles
  cv::Mat weight;
  size_t max_settled = 0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // where the grid search starts: the robot's cell, or the nearest passable one
  std::unique_ptr<GridPlanner> planner;
};

class NavigationLoop final : public Policy {
 public:
  NavigationLoop(const LoopConfig& c, std::unique_ptr<GoalSelector> selector, std::unique_ptr<Detector> detector,
                 EamFactory make_eam)
      : config_(c), selector_(std::move(selector)), detector_(std::move(detector)), make_eam_(std::move(make_eam)),
        rng_(0), log_(Log("agent")) {
    if (!detector_) detector_ = std::make_unique<ObservationDetector>();
  }

  void Reset(const Task& task, const api::Observation& first) override {
    const auto t0 = Clock::now();
    times_ = {};
    task_ = task;
    rng_ = Rng(task.seed ^ 0x51ed270b27f4a1c3ULL);
    detector_->Reset(task.seed);
    selector_->Reset(task.target, task.seed);
    map_ = std::make_unique<OccupancyMap>(first.pose);
    eam_ = make_eam_ ? make_eam_(*map_) : nullptr;
    if (eam_) {
      switch (truth_.rooms) {
        case Privileged::Rooms::kNone: break;
        case Privileged::Rooms::kSeen: eam_->SetRoomOracle(truth_.room_at, /*unseen_too=*/false, /*seen_too=*/true); break;
        case Privileged::Rooms::kAll: eam_->SetRoomOracle(truth_.room_at, /*unseen_too=*/true, /*seen_too=*/true); break;
        case Privileged::Rooms::kUnseen: eam_->SetRoomOracle(truth_.room_at, /*unseen_too=*/true, /*seen_too=*/false); break;
      }
    }
    // A mask whose median depth is the sensor's far clamp lies somewhere beyond
    // max_depth, in the direction of its position: the object map keeps it as
    // a lead (a candidate to approach), never as a place to stop at.
    ObjectMapConfig oc;
    oc.far_range = task.sensor.max_depth - kFarClamp;
    objects_ = ObjectMap(oc);
    last_pose_ = first.pose;
    FieldFollowerConfig fc;
    fc.turn_penalty = config_.turn_penalty;
    fc.lookahead = config_.lookahead;
    follower_ = FieldFollower(fc);
    goal_.reset();
    unreachable_plans_ = 0;
    checked_.clear();
    given_up_.clear();
    spent_.clear();
    steps_since_plan_ = 0;
    spins_left_ = config_.initial_spin;
    state_ = spins_left_ > 0 ? State::kLookAround : State::kExplore;
    looked_again_ = 0;
    region_visits_ = 0;
    facing_turns_ = 0;
    last_action_ = api::Action::kStop;
    stop_reason_.clear();
    stats_ = {};
    Observe(first);
    // What is not perception or mapping (making the maps, resetting the parts) counts as planning.
    times_.planning += Seconds(t0) - times_.perception - times_.mapping - times_.eam;
  }

  api::Action Act(const api::Observation& o) override {
    const auto t0 = Clock::now();
    const double before = times_.perception + times_.mapping + times_.eam + selector_->reasoning().seconds;
    last_action_ = Decide(o);
    log_->debug("step {} at ({:.2f}, {:.2f}, {:.0f} deg){}: {}", o.step, o.pose.x, o.pose.y,
                o.pose.yaw * 180.0 / M_PI, o.collided ? " collided" : "", api::ActionName(last_action_));
    times_.planning +=
        Seconds(t0) - (times_.perception + times_.mapping + times_.eam + selector_->reasoning().seconds - before);
    return last_action_;
  }

  std::string stop_reason() const override { return stop_reason_; }
  PartTimes part_times() const override {
    PartTimes t = times_;
    t.reasoning = selector_->reasoning().seconds;
    return t;
  }
  // Room ground truth goes into the EAM's room-type layer (a policy without one cannot take it).
  bool Grant(const Privileged& truth) override {
    if (!make_eam_ || truth.rooms == Privileged::Rooms::kNone || !truth.room_at) return false;
    truth_ = truth;
    return true;
  }
  bool room_map(RoomTypeMap* out) const override {
    if (!eam_) return false;
    *out = eam_->Export();
    return true;
  }
  bool room_map_predicted_now(RoomTypeMap* out) const override {
    if (!eam_) return false;
    if (eam_->room_oracle() || !eam_->config().diffusion) return room_map(out);
    eam::EnvironmentalAttributesMap copy(*eam_);  // its obstacles as of the last plan, a few steps ago
    copy.Predict(Eigen::Vector2d(last_pose_.x, last_pose_.y));
    *out = copy.Export();
    return true;
  }
  PolicyStats stats() const override {
    PolicyStats s = stats_;
    s.approaching_at_end = state_ == State::kApproach && last_action_ != api::Action::kStop;
    if (s.approaching_at_end) s.end_target = target_;
    s.recoveries = follower_.recoveries();
    s.reasoning = selector_->reasoning();
    if (eam_) {
      s.eam_predictions = eam_->stats().predictions;
      s.eam_predict_seconds = eam_->stats().predict_seconds;
    }
    return s;
  }

 private:
  // The goal being followed: a frontier (its centroid names it across
  // replans) or a cell near the target.
  struct Goal {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    Eigen::Vector2d waypoint = Eigen::Vector2d::Zero();
    bool point = false;  // a search point of the strategy (not a frontier)
    bool target = false; // a cell near the target (not a frontier)
  };

  // What the loop is doing. The transitions, all through Enter():
  //   look-around -> explore      the turns are done (LookAroundStep)
  //   explore -> look-around      nothing left to go to, a look again left (StopOrLookAgain)
  //   any -> approach             a target is believed, or another one replaces it (Believe)
  //   explore/look-around -> verify   a detection of the target not yet believed (StartVerify)
  //   approach/verify -> explore or look-around   the target dropped: not believed, lost, out of
  //                               reach (DropTarget; a look around the chase interrupted goes on)
  //   approach -> stopped         within reach of the believed target; any -> stopped: nothing left
  // Facing a frontier at its waypoint and the follower's stuck recovery are
  // steps of the state that follows a goal (explore or approach).
  enum class State {
    kLookAround,  // turning in place: the start's full turn, or a look again
    kExplore,     // following the strategy's goal (a frontier, a search point, an unexplored region)
    kApproach,    // following the way to the believed target
    kVerify,      // following the way to a detected, not yet believed target, to look closer
    kStopped,
  };
  static const char* StateName(State s) {
    switch (s) {
      case State::kLookAround: return "look-around";
      case State::kExplore: return "explore";
      case State::kApproach: return "approach";
      case State::kVerify: return "verify";
      case State::kStopped: return "stopped";
    }
    return "?";
  }
  void Enter(State next, const char* why) {
    if (next != state_) log_->debug("step {}: {} -> {} ({})", step_, StateName(state_), StateName(next), why);
    state_ = next;
  }
  bool chasing() const { return state_ == State::kApproach || state_ == State::kVerify; }
  // After a chase: the look around it interrupted, or exploring.
  void Resume(const char* why) { Enter(spins_left_ > 0 ? State::kLookAround : State::kExplore, why); }

  api::Action Decide(const api::Observation& o) {
    if (o.step > 0) Observe(o);
    step_ = o.step;
    if (state_ == State::kStopped) return api::Action::kStop;
    const Eigen::Vector2d here(o.pose.x, o.pose.y);
    // Target believed: head for it, stop within reach. Not yet believed but
    // detected: go and look closer (verify), stopping only once believed.
    const ObjectHypothesis* t =
        config_.explore_only ? nullptr : objects_.Best(task_.target, config_.min_confidence, config_.min_share,
                                                             config_.min_detections);
    if (t && Checked(t->position.head<2>(), given_up_)) t = nullptr;
    if (t) {
      Believe(*t, o.step);
      const Eigen::Vector2d at = t->position.head<2>();  // this frame's estimate (target_ moves only past 0.3 m)
      if ((at - here).norm() < config_.stop_distance) return StopAtTarget(at);
    } else if (!chasing() && config_.candidate_confidence > 0.0 && !config_.explore_only) {
      StartVerify(here);
    }
    if (state_ == State::kVerify) VerifyStep(here);
    if (state_ == State::kLookAround) return LookAroundStep();
    return FollowStep(o, t != nullptr);
  }

  // `t` is believed: the target from now on (a new one, or one that moved).
  void Believe(const ObjectHypothesis& t, int step) {
    const Eigen::Vector2d target = t.position.head<2>();
    if (state_ == State::kApproach && (target - target_).norm() <= 0.3) return;
    if (state_ == State::kApproach && (target - target_).norm() > 1.0) ++stats_.dropped_lost;  // another target now
    Enter(State::kApproach, "a target believed");
    target_ = target;
    goal_.reset();
    if (stats_.beliefs.size() < kMaxBeliefs &&
        (stats_.beliefs.empty() || (stats_.beliefs.back().position - target).norm() > 0.3)) {
      stats_.beliefs.push_back({step, target});
    }
    unreachable_plans_ = 0;
    if (log_->should_log(spdlog::level::debug)) {
      log_->debug("believed {} at ({:.2f}, {:.2f}, {:.2f}): confidence {:.2f}, {} detections ({} ranged), share {:.2f}",
                  api::ObjectCategoryName(t.category), t.position.x(), t.position.y(), t.position.z(), t.confidence,
                  t.observations, t.ranged, objects_.Share(t));
    }
  }

  // The nearest detection of the target not yet ruled out, its label not
  // outweighed at its spots (a lead at the depth clamp has none: it goes),
  // to be looked at closer.
  void StartVerify(const Eigen::Vector2d& here) {
    const ObjectHypothesis* best = nullptr;
    for (const ObjectHypothesis& h : objects_.objects()) {
      if (h.category != task_.target || h.confidence < config_.candidate_confidence) continue;
      if (Checked(h.position.head<2>(), checked_) || Checked(h.position.head<2>(), given_up_)) continue;
      if (best && (h.position.head<2>() - here).norm() >= (best->position.head<2>() - here).norm()) continue;
      if (h.ranged > 0 && objects_.Share(h) < config_.min_share) continue;
      best = &h;
    }
    if (!best) return;
    Enter(State::kVerify, "a detection to look at closer");
    candidate_index_ = static_cast<size_t>(best - objects_.objects().data());
    candidate_steps_ = 0;
    target_ = best->position.head<2>();
    goal_.reset();
  }

  // Going to look closer: a candidate is dropped, not believed, as soon as
  // other labels outweigh it at its spots (a confusion shows itself as the
  // robot nears), or when it is as near as stop_distance and still not
  // believed. That bounds what a false detection costs.
  void VerifyStep(const Eigen::Vector2d& here) {
    ++candidate_steps_;
    ZSN_CHECK(candidate_index_ < objects_.objects().size());
    const ObjectHypothesis& h = objects_.objects()[candidate_index_];
    // Its estimate moves as detections come (a lead placed by its first ranged one): follow it.
    if ((h.position.head<2>() - target_).norm() > 0.5) {
      target_ = h.position.head<2>();
      goal_.reset();
    }
    if ((target_ - here).norm() < config_.stop_distance || (h.ranged > 0 && objects_.Share(h) < config_.min_share)) {
      DropTarget(checked_, &stats_.dropped_not_believed);
    }
  }

  api::Action LookAroundStep() {
    if (--spins_left_ == 0) Enter(State::kExplore, "the turns are done");
    ++stats_.look_around_steps;
    return api::Action::kTurnLeft;
  }

  // Explore, approach or verify: plan when due, follow the goal's field, and
  // at the goal see to it (ArriveAtTarget, ArriveAtGoal) and plan again.
  api::Action FollowStep(const api::Observation& o, bool believed) {
    const bool due = ++steps_since_plan_ >= config_.replan_every;
    if (!goal_ || follower_.needs_replan() || due) {
      if (!Plan(o.pose)) return StopOrLookAgain();
    }
    std::optional<api::Action> a = follower_.Next(o.pose, o.collided);
    if (a) return *a;
    if (chasing() && goal_ && goal_->target) {
      if (const std::optional<api::Action> stop = ArriveAtTarget(Eigen::Vector2d(o.pose.x, o.pose.y), believed)) {
        return *stop;
      }
    } else if (goal_) {
      if (const std::optional<api::Action> turn = ArriveAtGoal(o.pose)) return *turn;
    }
    facing_turns_ = 0;
    goal_.reset();
    if (!Plan(o.pose)) return StopOrLookAgain();
    a = follower_.Next(o.pose, false);
    if (!a) {
      ++stats_.look_around_steps;
      return api::Action::kTurnLeft;
    }
    return *a;
  }

  // At the cell planned near the target: stop if it is within reach and
  // still believed (`believed`: it is then this target; another would have
  // taken its place); else it is dropped: lost, not believed, or out of reach.
  std::optional<api::Action> ArriveAtTarget(const Eigen::Vector2d& here, bool believed) {
    if (state_ == State::kApproach && (target_ - here).norm() < config_.reach_distance) {
      if (believed) return StopAtTarget(target_);
      DropTarget(checked_, &stats_.dropped_lost);
    } else if (state_ == State::kVerify) {
      // As near as the map allows, and not believed or not within reach: not chased again.
      DropTarget(checked_, &stats_.dropped_not_believed);
    } else {
      DropTarget(given_up_, &stats_.dropped_unreachable);
    }
    return std::nullopt;
  }

  // At a frontier's waypoint: face the frontier first (it may lie to the side
  // or behind); it is spent if it is still there once faced. A search point
  // reached and faced is done.
  std::optional<api::Action> ArriveAtGoal(const api::Pose& pose) {
    const Eigen::Vector2d d = goal_->centroid - Eigen::Vector2d(pose.x, pose.y);
    const double error = std::remainder(std::atan2(d.y(), d.x()) - pose.yaw, 2.0 * M_PI);
    if (d.norm() > 0.3 && std::abs(error) > kFaceTolerance && facing_turns_ < config_.face_turns) {
      ++facing_turns_;
      ++stats_.look_around_steps;
      return error > 0 ? api::Action::kTurnLeft : api::Action::kTurnRight;
    }
    if (goal_->point) {
      selector_->PointDone(goal_->centroid, true);
    } else {
      spent_.push_back(goal_->waypoint);
    }
    return std::nullopt;
  }

  bool Checked(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& list) const {
    for (const Eigen::Vector2d& q : list) {
      if ((p - q).norm() < 1.0) return true;
    }
    return false;
  }

  // Stops going to the target (`count` counts why) and keeps it in `list`.
  void DropTarget(std::vector<Eigen::Vector2d>& list, int* count) {
    ++*count;
    if (state_ == State::kVerify) stats_.dropped_candidate_steps += candidate_steps_;
    list.push_back(target_);
    Resume("the target dropped");
    goal_.reset();
  }

  api::Action Stop(const std::string& reason) {
    stop_reason_ = reason;
    Enter(State::kStopped, reason.c_str());
    return api::Action::kStop;
  }

  api::Action StopAtTarget(const Eigen::Vector2d& target) {
    stats_.stopped_at_target = true;
    stats_.stop_target = target;
    return Stop("target reached");
  }

  void Observe(const api::Observation& o) {
    auto t = Clock::now();
    std::vector<Detection> detections = detector_->Detect(o, task_.sensor);
    if (stats_.target_first_seen_step < 0) {
      for (const Detection& d : detections) {
        if (d.category == task_.target) stats_.target_first_seen_step = o.step;
      }
    }

    times_.perception += Seconds(t);
    t = Clock::now();
    map_->Integrate(o, task_.sensor);
    map_->MarkVisited(o.pose);
    if (o.collided && last_action_ == api::Action::kMoveForward) {
      map_->MarkCollision(last_pose_, o.pose, config_.robot_radius);
    }
    last_pose_ = o.pose;
    objects_.Add(detections, o.step);
    times_.mapping += Seconds(t);
    if (eam_) {
      t = Clock::now();
      eam_->Observe(o, task_.sensor, detections);  // its propagation and predictions wait for a plan (Plan)
      times_.eam += Seconds(t);
    }
  }

  // Nothing to go to: look around once more (a full turn in place can show
  // the way out of a corner the map has closed), at most look_again times an
  // episode; then stop with the reason of the last plan.
  api::Action StopOrLookAgain() {
    if (looked_again_ < config_.look_again) {
      ++looked_again_;
      spins_left_ = 10;  // this turn and ten more: eleven turns in place
      Enter(State::kLookAround, "nothing left to go to: a look again");
      goal_.reset();
      ++stats_.look_around_steps;
      return api::Action::kTurnLeft;
    }
    return Stop(no_plan_reason_);
  }

  // The map cropped to the known part (plus a margin), its traversable cells
  // and the search from the robot. `squeeze` 1: half the robot radius within
  // 0.6 m of the robot (a way out of a corner the coarse cells have closed);
  // 2: half the radius everywhere (a passage that bumps or coarse cells have
  // closed on the map, tried before giving up: collisions mark what really blocks).
  PlanView View(const api::Pose& pose, int squeeze) const {
    PlanView v;
    const int margin = 3;
    cv::Rect known = map_->known_bounds();
    known = cv::Rect(known.x - margin, known.y - margin, known.width + 2 * margin, known.height + 2 * margin);
    v.frame = map_->frame().Crop(known);
    const cv::Mat not_obstacle = v.frame.grid != static_cast<int>(Cell::kObstacle);
    cv::Mat dist;
    cv::distanceTransform(not_obstacle, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const double r = v.frame.resolution;
    const cv::Mat free = v.frame.grid == static_cast<int>(Cell::kFree);
    v.traversable = free & (dist > config_.robot_radius / r);
    if (!v.frame.trail.empty()) v.traversable |= v.frame.trail & not_obstacle;
    v.steppable = v.traversable | (free & (dist > 0.5 * config_.robot_radius / r));
    if (squeeze == 2) {
      v.traversable |= free & (dist > 0.5 * config_.robot_radius / r);
    } else if (squeeze == 1) {
      cv::Mat near = cv::Mat::zeros(v.traversable.size(), CV_8U);
      cv::circle(near, v.frame.ToCell(pose.x, pose.y), static_cast<int>(std::lround(0.6 / r)), cv::Scalar(255), -1);
      v.traversable |= free & (dist > 0.5 * config_.robot_radius / r) & near;
    }
    GridPlannerConfig gc;
    gc.resolution = r;
    gc.robot_radius = config_.robot_radius;
    gc.clearance_cost = config_.clearance_cost;
    gc.max_settled = config_.max_planner_cells;
    // The robot's own cell may be just off the traversable set (near a wall): start from the nearest.
    Eigen::Vector2d start(pose.x, pose.y);
    if (const auto s = api::NearestPassable(v.traversable, v.frame.ToCell(pose.x, pose.y), 5)) {
      start = v.frame.Center(*s);
    }
    v.weight = ClearanceWeight(dist, gc);
    v.max_settled = gc.max_settled;
    v.start = start;
    v.planner = std::make_unique<GridPlanner>(v.traversable, v.weight, v.frame.origin, start, gc);
    return v;
  }

  bool Plan(const api::Pose& pose) {
    steps_since_plan_ = 0;
    ++stats_.replans;
    // The 2D map is projected once here (mapping); the plan views and the
    // EAM's propagation and predictions read that projection.
    auto t = Clock::now();
    const MapFrame frame = map_->frame();
    times_.mapping += Seconds(t);
    if (eam_) {
      t = Clock::now();
      eam_->Refresh(Eigen::Vector2d(pose.x, pose.y), [&frame] { return frame; });
      times_.eam += Seconds(t);
    }
    std::optional<PlanView> views[3];
    auto view = [&](int squeeze) -> const PlanView& {
      if (!views[squeeze]) views[squeeze] = View(pose, squeeze);
      return *views[squeeze];
    };
    if (chasing()) {
      // The target first, squeezed through if need be (a door the map has
      // narrowed by bumps: the target is worth the try before any frontier).
      for (int squeeze : {0, 1, 2}) {
        const PlanView& v = view(squeeze);
        if (v.planner->start_ok() && PlanToTarget(v, pose)) {
          unreachable_plans_ = 0;
          return true;
        }
      }
      // Not reachable on the map yet: a candidate is dropped; a believed
      // target is kept, and the frontier toward it explored (tried again at
      // every replan, kMaxUnreachablePlans times at most).
      if (state_ == State::kVerify) {
        DropTarget(checked_, &stats_.dropped_unreachable);
      } else if (++unreachable_plans_ > kMaxUnreachablePlans) {
        DropTarget(given_up_, &stats_.dropped_unreachable);
      }
    }
    for (int squeeze : {0, 1, 2}) {
      const PlanView& v = view(squeeze);
      if (!v.planner->start_ok()) {
        no_plan_reason_ = "boxed in on the map";
        continue;
      }
      if (PlanToFrontier(v, pose)) return true;
    }
    // Nothing to go to, the target out of reach too: it is given up (the
    // looks around that follow may open a way to something else).
    if (state_ == State::kApproach) DropTarget(given_up_, &stats_.dropped_unreachable);
    return false;
  }

  // The reached cell within stop_distance of the target with the cheapest
  // path; else the reached cell nearest the target within 1.2 m.
  bool PlanToTarget(const PlanView& v, const api::Pose& pose) {
    const cv::Point c = v.frame.ToCell(target_.x(), target_.y());
    const double r = v.frame.resolution;
    const int reach = static_cast<int>(std::ceil(1.2 / r));
    std::optional<cv::Point> best_in, best_near;
    double best_cost = std::numeric_limits<double>::infinity(), best_dist = best_cost;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const cv::Point q(c.x + dx, c.y + dy);
        if (!v.planner->Reached(q)) continue;
        const double d = (v.frame.Center(q) - target_).norm();
        if (d > 1.2) continue;
        const double cost = v.planner->Cost(q);
        if (d < config_.stop_distance - 0.1 && cost < best_cost) {
          best_cost = cost;
          best_in = q;
        }
        if (d < best_dist) {
          best_dist = d;
          best_near = q;
        }
      }
    }
    const std::optional<cv::Point> goal = best_in ? best_in : best_near;
    if (!goal) return false;  // not reachable on this view of the map
    Goal g{target_, v.frame.Center(*goal)};
    g.target = true;
    return Follow(v, pose, *goal, g);
  }

  bool PlanToFrontier(const PlanView& v, const api::Pose& pose) {
    FrontierConfig fc;
    fc.min_cells = config_.min_frontier_cells;
    fc.robot_radius = config_.robot_radius;
    // Small segments (a doorway seen at an angle, a gap behind furniture) are
    // candidates only when no big one is left.
    fc.min_cells = std::min(config_.min_frontier_cells, kSmallestFrontier);
    std::vector<Frontier> all = FindFrontiersOnField(v.frame, v.planner->field().cost, fc), frontiers, small;
    for (Frontier& f : all) {
      bool spent = false;
      for (const Eigen::Vector2d& p : spent_) spent |= (f.waypoint - p).norm() < config_.spent_radius;
      if (spent) continue;
      if (static_cast<int>(f.size()) >= config_.min_frontier_cells) {
        frontiers.push_back(std::move(f));
      } else {
        small.push_back(std::move(f));
      }
    }
    if (frontiers.empty()) frontiers = std::move(small);
    if (eam_) {
      const auto t = Clock::now();
      eam_->SetFrontiers(frontiers, v.frame);
      times_.eam += Seconds(t);
    }
    // The turn each one needs to set off: toward its path's point a metre on.
    for (Frontier& f : frontiers) {
      const std::vector<cv::Point> path = v.planner->field().PathTo(f.waypoint_cell);
      if (path.size() < 2) continue;
      const Eigen::Vector2d ahead = v.frame.Center(path[std::min<size_t>(path.size() - 1, 10)]);
      const Eigen::Vector2d d = ahead - Eigen::Vector2d(pose.x, pose.y);
      if (d.norm() > 1e-6) f.initial_turn = std::remainder(std::atan2(d.y(), d.x()) - pose.yaw, 2.0 * M_PI);
    }
    if (state_ == State::kApproach && !frontiers.empty()) {
      // A believed target the map cannot reach yet: the frontier that opens
      // the way toward it (the path there plus the straight line on to it).
      size_t best = frontiers.size();
      double best_cost = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < frontiers.size(); ++i) {
        const double c = v.planner->Cost(frontiers[i].waypoint_cell) + (frontiers[i].centroid - target_).norm();
        if (std::isfinite(c) && c < best_cost) best_cost = c, best = i;
      }
      if (best < frontiers.size()) {
        const Frontier& f = frontiers[best];
        if (!goal_ || goal_->target || (goal_->centroid - f.centroid).norm() > config_.keep_goal_distance) NewGoal(-1.0);
        return Follow(v, pose, f.waypoint_cell, Goal{f.centroid, f.waypoint});
      }
    }
    GoalContext ctx;
    ctx.target = task_.target;
    ctx.pose = pose;
    ctx.step = step_;
    ctx.map = &v.frame;
    ctx.frontiers = &frontiers;
    ctx.objects = &objects_;
    ctx.rng = &rng_;
    ctx.eam = eam_.get();
    ctx.path_lengths = [this, &v, &pose](const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& to) {
      return PathLengths(v, pose, from, to);
    };
    // The strategy's search point first (MHR's object level).
    for (int tries = 0; tries < kMaxPointTries; ++tries) {
      const std::optional<Eigen::Vector2d> p = selector_->SearchPoint(ctx);
      if (!p) break;
      const std::optional<cv::Point> cell = NearestReached(v, *p, kPointReach);
      if (!cell) {
        selector_->PointDone(*p, false);
        continue;
      }
      // A search point's chance is of the robot's own room, not of a region
      // ahead: recorded without one (the calibration is of frontiers' values).
      if (!goal_ || !goal_->point || (goal_->centroid - *p).norm() > 1e-6) NewGoal(-1.0);
      Goal g{*p, v.frame.Center(*cell)};
      g.point = true;
      return Follow(v, pose, *cell, g);
    }
    if (frontiers.empty()) {
      no_plan_reason_ = all.empty() ? "no frontiers left" : "no frontier left that could be seen from its waypoint";
      const std::optional<cv::Point> cell =
          region_visits_ < kMaxRegionVisits ? UnexploredRegionWaypoint(v) : std::nullopt;
      if (cell) {
        // A big unknown region still borders reachable space: go and look.
        ++region_visits_;
        NewGoal(-1.0);
        return Follow(v, pose, *cell, Goal{v.frame.Center(*cell), v.frame.Center(*cell)});
      }
      return false;
    }
    if (goal_ && !chasing() && !goal_->point) {
      // The goal's frontier, if still there: the segment with a cell nearest
      // the goal's centroid, within keep_goal_distance (a segment grows and
      // splits as the robot nears it, so its centroid moves).
      ctx.current = FrontierNear(frontiers, v.frame, goal_->centroid, config_.keep_goal_distance);
    }
    const std::optional<size_t> pick = selector_->Choose(ctx);
    if (!pick || *pick >= frontiers.size()) {
      no_plan_reason_ = "the strategy chose no frontier";
      return false;
    }
    if (frontiers.size() >= 2) {
      // Telemetry: would nearest-frontier have chosen the same?
      ++stats_.decisions;
      if (nearest_->Choose(ctx) != pick) ++stats_.decisions_unlike_nearest;
    }
    if (!ctx.current || *ctx.current != *pick) NewGoal(selector_->last_chance());
    const Frontier& f = frontiers[*pick];
    return Follow(v, pose, f.waypoint_cell, Goal{f.centroid, f.waypoint});
  }

  // The traversable cells of a corridor corridor_width across around an
  // RRT-Connect path from the grid search's start (the robot's cell, or the
  // nearest passable one) to the goal cell on the agent's map; nullopt where
  // the sampling planner finds no path (counted).
  std::optional<cv::Mat> SampledCorridor(const PlanView& v, const cv::Point& cell) {
    PlannerConfig pc;
    pc.resolution = v.frame.resolution;
    const uint64_t seed = task_.seed * 1000003ULL + static_cast<uint64_t>(step_);
    const PlanResult p = PlanPath(v.traversable, v.frame.origin, v.start, v.frame.Center(cell), seed, pc);
    if (!p.ok) {
      ++stats_.sampled_path_failures;
      log_->debug("rrt-connect: {}; the grid field instead", p.reason);
      return std::nullopt;
    }
    ++stats_.sampled_paths;
    std::vector<cv::Point> line;
    for (const Eigen::Vector2d& q : p.path) line.push_back(v.frame.ToCell(q.x(), q.y()));
    line.push_back(cell);
    cv::Mat corridor = cv::Mat::zeros(v.traversable.size(), CV_8U);
    const int across = std::max(1, static_cast<int>(std::lround(config_.corridor_width / v.frame.resolution)));
    cv::polylines(corridor, line, false, cv::Scalar(255), across);
    cv::Mat out;
    cv::bitwise_and(v.traversable, corridor, out);
    return out;
  }

  // A new exploration goal, with the chance its strategy gave it (< 0: none).
  void NewGoal(double chance) {
    ++stats_.frontiers_chosen;
    if (stats_.goals.size() < kMaxGoalChoices) stats_.goals.push_back({step_, chance});
  }

  // The reached cell nearest `p` within `radius` m; nullopt when none.
  std::optional<cv::Point> NearestReached(const PlanView& v, const Eigen::Vector2d& p, double radius) const {
    const cv::Point c = v.frame.ToCell(p.x(), p.y());
    const int reach = static_cast<int>(std::ceil(radius / v.frame.resolution));
    std::optional<cv::Point> best;
    double best_d = radius;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const cv::Point q(c.x + dx, c.y + dy);
        if (!v.planner->Reached(q)) continue;
        const double d = (v.frame.Center(q) - p).norm();
        if (d <= best_d) {
          best_d = d;
          best = q;
        }
      }
    }
    return best;
  }

  // Path lengths on the plan's map (GoalContext::path_lengths): from the robot
  // the plan's own search; from elsewhere one more search.
  std::vector<double> PathLengths(const PlanView& v, const api::Pose& pose, const Eigen::Vector2d& from,
                                  const std::vector<Eigen::Vector2d>& to) const {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> out(to.size(), inf);
    const bool robot = (from - Eigen::Vector2d(pose.x, pose.y)).norm() < 0.3;
    api::DistanceField field;
    if (!robot) {
      const std::optional<cv::Point> start = NearestReached(v, from, kPointReach);
      if (!start) return out;
      field = api::WeightedDistances(v.traversable, {*start}, v.frame.resolution, v.weight, v.max_settled);
    }
    for (size_t i = 0; i < to.size(); ++i) {
      const std::optional<cv::Point> cell = NearestReached(v, to[i], kPointReach);
      if (!cell) continue;
      if (robot) {
        out[i] = v.planner->Cost(*cell);
      } else {
        const float c = field.cost.at<float>(cell->y, cell->x);
        if (std::isfinite(c)) out[i] = c;
      }
    }
    return out;
  }

  // A reached cell bordering an unknown region larger than
  // min_unexplored_area, away from the spent waypoints; nullopt when none.
  std::optional<cv::Point> UnexploredRegionWaypoint(const PlanView& v) const {
    const double r = v.frame.resolution;
    const cv::Mat unknown = v.frame.grid == static_cast<int>(Cell::kUnknown);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(unknown, labels, stats, centroids, 4, CV_32S);
    const int min_cells = static_cast<int>(std::ceil(config_.min_unexplored_area / (r * r)));
    std::vector<char> big(n, 0);
    for (int l = 1; l < n; ++l) {
      const cv::Rect b(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                       stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
      const bool at_edge = b.x == 0 || b.y == 0 || b.br().x >= unknown.cols || b.br().y >= unknown.rows;
      // Regions reaching the crop's edge are the outside of what is known (no room seen from inside).
      big[l] = stats.at<int>(l, cv::CC_STAT_AREA) >= min_cells && !at_edge;
    }
    std::optional<cv::Point> best;
    double best_cost = std::numeric_limits<double>::infinity();
    const int reach = static_cast<int>(std::ceil(1.0 / r));
    for (int y = 0; y < labels.rows; ++y) {
      for (int x = 0; x < labels.cols; ++x) {
        const int l = labels.at<int>(y, x);
        if (l <= 0 || !big[l]) continue;
        // A reached cell within a metre of this unknown cell.
        for (int dy = -reach; dy <= reach; dy += 2) {
          for (int dx = -reach; dx <= reach; dx += 2) {
            const cv::Point q(x + dx, y + dy);
            if (!v.planner->Reached(q)) continue;
            const Eigen::Vector2d p = v.frame.Center(q);
            bool spent = false;
            for (const Eigen::Vector2d& s : spent_) spent |= (p - s).norm() < config_.spent_radius;
            const double cost = v.planner->Cost(q);
            if (!spent && cost < best_cost) {
              best_cost = cost;
              best = q;
            }
          }
        }
      }
    }
    return best;
  }

  // Follows the cost-to-go field of a reached cell: one more grid search, from the goal.
  bool Follow(const PlanView& v, const api::Pose& pose, const cv::Point& cell, const Goal& goal) {
    log_->debug("plan at ({:.2f}, {:.2f}, {:.0f} deg): {} goal ({:.2f}, {:.2f}) waypoint ({:.2f}, {:.2f}) cost {:.2f}",
                        pose.x, pose.y, pose.yaw * 180.0 / M_PI, chasing() ? "target" : "frontier", goal.centroid.x(),
                        goal.centroid.y(), goal.waypoint.x(), goal.waypoint.y(), v.planner->Cost(cell));
    if (!v.planner->Reached(cell)) {
      no_plan_reason_ = "no path to any frontier";
      return false;
    }
    api::DistanceField to_goal;
    if (config_.planner == "rrt-connect") {
      if (const std::optional<cv::Mat> corridor = SampledCorridor(v, cell)) {
        to_goal = api::WeightedDistances(*corridor, {cell}, v.frame.resolution, v.weight, v.max_settled);
        // A path that clips a corner can leave the start outside the corridor's field: the grid field then.
        const cv::Point s = v.frame.ToCell(v.start.x(), v.start.y());
        if (!v.frame.InBounds(s) || !std::isfinite(to_goal.cost.at<float>(s))) {
          ++stats_.sampled_path_failures;
          to_goal = {};
        }
      }
    }
    if (to_goal.cost.empty()) {
      to_goal = api::WeightedDistances(v.traversable, {cell}, v.frame.resolution, v.weight, v.max_settled);
    }
    follower_.SetField(std::move(to_goal.cost), v.steppable, v.frame.origin, v.frame.Center(cell));
    goal_ = goal;
    return true;
  }

  LoopConfig config_;
  std::unique_ptr<GoalSelector> selector_;
  std::unique_ptr<GoalSelector> nearest_ = MakeNearestFrontierSelector();  // for the decisions telemetry only
  std::unique_ptr<Detector> detector_;
  EamFactory make_eam_;
  Privileged truth_;  // privileged configurations only (Grant)
  std::unique_ptr<eam::EnvironmentalAttributesMap> eam_;
  Task task_;
  Rng rng_;
  std::unique_ptr<OccupancyMap> map_;
  ObjectMap objects_;
  FieldFollower follower_;
  std::optional<Goal> goal_;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  State state_ = State::kLookAround;
  size_t candidate_index_ = 0;              // verify: the hypothesis in the object map
  int candidate_steps_ = 0;                 // steps spent going to the candidate
  int unreachable_plans_ = 0;               // plans in a row the believed target was out of the map's reach
  std::vector<Eigen::Vector2d> checked_;    // candidates looked at closely and not believed
  std::vector<Eigen::Vector2d> given_up_;   // believed targets that could not be come near
  api::Action last_action_ = api::Action::kStop;
  api::Pose last_pose_;                     // where the last observation was made
  int steps_since_plan_ = 0;
  int step_ = 0;                              // the step being decided
  int spins_left_ = 0;                      // look-around: turns left (kept while a chase interrupts it)
  int looked_again_ = 0;
  int region_visits_ = 0;
  int facing_turns_ = 0;                      // turns made to face the frontier reached
  static constexpr double kFarClamp = 0.05;  // m: a median depth this near max_depth is the clamp's
  static constexpr double kFaceTolerance = M_PI / 4;  // a frontier within 45 degrees of the heading is in view
  static constexpr int kSmallestFrontier = 3;  // cells: a frontier segment smaller than this is noise
  static constexpr int kMaxRegionVisits = 4;  // goals at unknown regions without a frontier, an episode
  static constexpr double kPointReach = 1.2;  // m: a search point is approached at a reached cell this near it
  static constexpr int kMaxPointTries = 8;    // unreachable search points dropped in one plan, at most
  static constexpr int kMaxUnreachablePlans = 30;  // plans a believed target stays out of the map's reach before it is given up
  std::vector<Eigen::Vector2d> spent_;  // waypoints reached while their frontier stayed
  std::string stop_reason_, no_plan_reason_;
  PartTimes times_;
  PolicyStats stats_;
  std::shared_ptr<spdlog::logger> log_;  // per-step messages at debug level (ZSN_LOG=debug)
};

}  // namespace

std::unique_ptr<Policy> MakeNavigationLoop(const LoopConfig& config, std::unique_ptr<GoalSelector> selector,
                                           std::unique_ptr<Detector> detector, EamFactory make_eam) {
  return std::make_unique<NavigationLoop>(config, std::move(selector), std::move(detector), std::move(make_eam));
}

namespace {
// The loop's flags, declared once: LoopParams lists them, LoopConfigFrom binds them.
const ParamTable<LoopConfig>& LoopTable() {
  static const ParamTable<LoopConfig> t = [] {
    using C = LoopConfig;
    ParamTable<C> t;
    t.Add("stop_distance", &C::stop_distance, "m from the detected target's estimated position at which to stop")
        .Add("min_confidence", &C::min_confidence, "summed detection scores before the target is believed")
        .Add("min_share", &C::min_share,
             "share of the labels at a hypothesis's detections' spots (0.35 m) that must name the target")
        .Add("min_detections", &C::min_detections,
             "detections of a hypothesis at a known range (not at the depth clamp) before it is believed")
        .Add("candidate_confidence", &C::candidate_confidence,
             "summed scores at which a detected, not yet believed target is approached (0: never)")
        .Add("replan_every", &C::replan_every, "steps between replans on the way to a goal")
        .Add("initial_spin", &C::initial_spin, "30-degree turns in place at the start")
        .Add("face_turns", &C::face_turns, "turns at most to face a frontier whose waypoint was reached, before it is spent")
        .Add("look_again", &C::look_again, "full looks around when nothing is left to go to, before stopping")
        .Add("min_frontier_cells", &C::min_frontier_cells,
             "frontier segments smaller than this (0.1 m cells) are goals only when no bigger one is left")
        .Add("turn_penalty", &C::turn_penalty, "m of cost-to-go a turn must save (the follower)")
        .Add("lookahead", &C::lookahead, "forward steps the follower looks ahead on each heading")
        .Add("clearance_cost", &C::clearance_cost, "grid planner: extra step weight at the traversable edge")
        .Add("min_unexplored_area", &C::min_unexplored_area,
             "m^2: an unknown region this big next to reachable space forbids a stop")
        .Add("explore_only", &C::explore_only,
             "1: never go to the target, explore until nothing is left (the EAM's validation)")
        .Add("planner", &C::planner,
             "the path followed to a goal: grid (the cost field's) or rrt-connect (OMPL's, on the agent's map)");
    return t;
  }();
  return t;
}
}  // namespace

const std::vector<ParamSpec>& LoopParams() {
  static const std::vector<ParamSpec> p = LoopTable().Specs();
  return p;
}

LoopConfig LoopConfigFrom(const Params& params) {
  const LoopConfig c = LoopTable().Bind(params);
  if (c.planner != "grid" && c.planner != "rrt-connect") {
    throw Error("planner must be \"grid\" or \"rrt-connect\", not \"" + c.planner + "\"");
  }
  return c;
}

}  // namespace zsn::agent
