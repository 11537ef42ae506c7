#include "agent/policies/mhr_policy.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <limits>

#include "agent/eam/beyond.h"
#include "agent/eam/eam.h"
#include "agent/planning/tsp.h"
#include "agent/policies/eam_policy.h"
#include "agent/policies/reasoner_params.h"
#include "agent/policies/strategies.h"
#include "agent/reasoning/pictures.h"
#include "agent/reasoning/registry.h"
#include "core/error.h"
#include "core/log.h"

namespace zsn::agent {
namespace {

namespace rs = reasoning;
using Clock = std::chrono::steady_clock;

// One stop of the tour: a frontier (named by its centroid across replans) or an object point.
struct Stop {
  bool frontier = true;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double found = -1.0;  // the chance the target is found there, as the reasoner gives it (< 0: none; the tour takes 0)
};

class MhrSelector final : public GoalSelector {
 public:
  MhrSelector(const MhrConfig& c, std::unique_ptr<rs::Reasoner> reasoner)
      : config_(c), reasoner_(std::move(reasoner)), log_(Log("reasoning")) {}

  void Reset(api::ObjectCategory target, uint64_t seed) override {
    target_ = target;
    seed_ = seed;
    reasoner_->Reset(seed);
    likely_.clear();
    asked_rooms_ = false;
    tour_.clear();
    visited_points_.clear();
    last_room_ = -1;
    last_decision_step_ = -1;
    last_chance_ = -1.0;
    stats_ = {};
    stats_.active = true;
  }

  std::optional<Eigen::Vector2d> SearchPoint(const GoalContext& ctx) override {
    const auto t0 = Clock::now();
    Update(ctx);
    stats_.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!tour_.empty() && !tour_.front().frontier) {
      last_chance_ = tour_.front().found;
      return tour_.front().position;
    }
    return std::nullopt;
  }

  void PointDone(const Eigen::Vector2d& point, bool /*reached*/) override {
    visited_points_.push_back(point);
    for (size_t i = 0; i < tour_.size(); ++i) {
      if (!tour_[i].frontier && (tour_[i].position - point).norm() < 1e-6) {
        tour_.erase(tour_.begin() + static_cast<long>(i));
        break;
      }
    }
    force_ = true;  // the next plan decides again
  }

  std::optional<size_t> Choose(const GoalContext& ctx) override {
    if (ctx.frontiers->empty()) return std::nullopt;
    // The tour's first frontier among the candidates; else the cheapest.
    while (!tour_.empty()) {
      if (!tour_.front().frontier) break;
      if (const std::optional<size_t> i = Match(ctx, tour_.front().position)) {
        last_chance_ = tour_.front().found;
        return i;
      }
      tour_.erase(tour_.begin());
    }
    last_chance_ = -1.0;
    return 0;
  }

  double last_chance() const override { return last_chance_; }
  ReasoningStats reasoning() const override { return stats_; }

 private:
  // The candidate frontier with a cell within 1 m of `centroid` (the nearest).
  std::optional<size_t> Match(const GoalContext& ctx, const Eigen::Vector2d& centroid) const {
    return FrontierNear(*ctx.frontiers, *ctx.map, centroid, 1.0);
  }

  // A reply's chance, or -1 where the backend gives none (the rank-only
  // backends: openai, random); the tour takes none as 0, so that their picks
  // are toured by path alone. A score is never read as a chance (the
  // embedded one's is already weighed by the path, which the tour counts
  // again).
  static double Chance(const rs::Ranked& x) {
    return std::isfinite(x.chance) && x.chance >= 0.0 ? std::min(x.chance, 1.0) : -1.0;
  }

  rs::Reply Ask(const rs::Request& q) {
    return AskCounted(*reasoner_, q, &stats_, *log_, "");
  }

  // Commonsense level: E_Q.
  void AskRooms() {
    asked_rooms_ = true;
    rs::Request q;
    q.question = rs::Question::kRooms;
    q.target = target_;
    q.candidates = rs::RoomCandidates();
    const rs::Reply a = Ask(q);
    double mass = 0.0;
    for (const rs::Ranked& x : a.ranked) {
      if (static_cast<int>(likely_.size()) >= config_.max_likely || mass >= config_.likely_mass) break;
      likely_.push_back(static_cast<api::RoomType>(x.id));
      mass += x.score;
    }
  }

  std::optional<api::RoomType> RobotRoom(const GoalContext& ctx) const {
    if (!ctx.eam) return std::nullopt;
    const cv::Point c = ctx.eam->ToCell({ctx.pose.x, ctx.pose.y});
    if (!ctx.eam->InBounds(c)) return std::nullopt;
    const eam::RoomVector v = ctx.eam->Rooms(c);
    const int t = ctx.eam->RoomType(c);
    if (t < 0 || v[t] < config_.room_confidence) return std::nullopt;
    return static_cast<api::RoomType>(t);
  }

  bool Likely(api::RoomType r) const { return std::find(likely_.begin(), likely_.end(), r) != likely_.end(); }

  void Update(const GoalContext& ctx) {
    if (!asked_rooms_ && !config_.text_only) AskRooms();
    const std::optional<api::RoomType> room = RobotRoom(ctx);
    const int room_id = room ? static_cast<int>(*room) : -1;
    // Events: nothing planned, the first frontier gone, a new room type, time.
    bool event = force_ || tour_.empty() || last_decision_step_ < 0 ||
                 ctx.step - last_decision_step_ >= config_.reason_every;
    if (room_id >= 0 && room_id != last_room_) event = true;
    if (!tour_.empty() && tour_.front().frontier && !Match(ctx, tour_.front().position)) event = true;
    if (room_id >= 0) last_room_ = room_id;
    if (!event) return;
    force_ = false;
    last_decision_step_ = ctx.step;
    Decide(ctx, room);
  }

  std::vector<api::ObjectCategory> ObjectsNear(const GoalContext& ctx, const Eigen::Vector2d& p) const {
    std::vector<api::ObjectCategory> out;
    for (const ObjectHypothesis& h : ctx.objects->objects()) {
      if (h.confidence < config_.min_object_confidence || (h.position.head<2>() - p).norm() > config_.near_distance) continue;
      if (std::find(out.begin(), out.end(), h.category) == out.end()) out.push_back(h.category);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  void Decide(const GoalContext& ctx, const std::optional<api::RoomType>& room) {
    const Eigen::Vector2d robot(ctx.pose.x, ctx.pose.y);
    const bool pictures = (reasoner_->wants_pictures() || !config_.picture_dir.empty()) && ctx.eam && !config_.text_only;
    RoomTypeMap picture_map;
    if (pictures) picture_map = ctx.eam->Export();
    std::vector<Stop> picks;
    bool keep_first = false;  // picks[0] is the frontier already followed: the tour starts there
    // Environment level.
    const std::vector<Frontier>& fs = *ctx.frontiers;
    if (!fs.empty()) {
      rs::Request q;
      q.question = config_.text_only ? rs::Question::kChooseText : rs::Question::kFrontiers;
      q.target = target_;
      q.likely_rooms = likely_;
      q.robot_room = room;
      std::vector<eam::Beyond> beyond;
      if (ctx.eam && !config_.text_only) {
        // Shared out among all the frontiers, shown or not: an unshown one
        // nearer a region keeps it from the shown ones.
        beyond = eam::RegionsBeyond(*ctx.eam, fs, *ctx.map, {config_.beyond_depth, config_.context_depth});
      }
      for (size_t i = 0; i < fs.size() && static_cast<int>(i) < config_.max_candidates; ++i) {
        rs::Candidate c;
        c.id = static_cast<int>(i) + 1;  // numbered from 1 on the picture
        c.position = fs[i].centroid;
        c.path_length = fs[i].path_length;
        c.turn_cost = config_.turn_cost * std::abs(fs[i].initial_turn) / (M_PI / 6);
        if (i < beyond.size()) {
          c.beyond.assign(beyond[i].area.begin(), beyond[i].area.end());
          c.beyond_unknown = beyond[i].unknown;
        }
        if (ctx.eam && !config_.text_only) {
          const eam::RoomVector v = ctx.eam->FrontierRooms(fs[i], *ctx.map);
          double sum = 0.0;
          for (float x : v) sum += x;
          if (sum > 0.0) {
            for (float x : v) c.rooms.push_back(x / sum);
          }
        }
        c.objects = ObjectsNear(ctx, fs[i].centroid);
        q.candidates.push_back(std::move(c));
      }
      if (pictures) AddPicture(q, "eam", rs::PaintEamPicture(picture_map, q.candidates, ctx.pose), ctx.step);
      const rs::Reply a = Ask(q);
      const double best = a.ranked.empty() ? 0.0 : a.ranked[0].score;
      // The frontier now followed stays first unless the best scores switch_ratio times as much.
      std::optional<size_t> head;
      if (!tour_.empty() && tour_.front().frontier) head = Match(ctx, tour_.front().position);
      for (const rs::Ranked& x : a.ranked) {
        if (head && x.id == static_cast<int>(*head) + 1 && best <= config_.switch_ratio * x.score) {
          picks.push_back({true, fs[*head].centroid, Chance(x)});
          keep_first = true;
        }
      }
      for (const rs::Ranked& x : a.ranked) {
        if (static_cast<int>(picks.size()) >= config_.frontier_picks) break;
        if (x.score < config_.keep_score * best && !picks.empty()) break;
        if (keep_first && x.id == static_cast<int>(*head) + 1) continue;
        picks.push_back({true, fs[static_cast<size_t>(x.id - 1)].centroid, Chance(x)});
      }
    }
    // Object level: in a room of a likely type.
    if (room && Likely(*room) && config_.object_picks > 0 && !config_.text_only) {
      rs::Request q;
      q.question = rs::Question::kObjects;
      q.target = target_;
      q.likely_rooms = likely_;
      q.robot_room = room;
      std::vector<const ObjectHypothesis*> seen;
      std::vector<Eigen::Vector2d> where;
      for (const ObjectHypothesis& h : ctx.objects->objects()) {
        const Eigen::Vector2d p = h.position.head<2>();
        if (h.category == target_ || h.confidence < config_.min_object_confidence) continue;
        if ((p - robot).norm() > config_.object_radius) continue;
        bool visited = false;
        for (const Eigen::Vector2d& v : visited_points_) visited |= (v - p).norm() < 1.0;
        if (visited) continue;
        if (ctx.eam) {
          // In the robot's room: a typed cell of another type is another room.
          const cv::Point c = ctx.eam->ToCell(p);
          if (ctx.eam->InBounds(c) && ctx.eam->RoomType(c) >= 0 && ctx.eam->RoomType(c) != static_cast<int>(*room)) continue;
        }
        seen.push_back(&h);
        where.push_back(p);
      }
      if (!where.empty()) {
        const std::vector<double> lengths = ctx.path_lengths(robot, where);
        for (size_t i = 0; i < seen.size(); ++i) {
          // Far by path (another room behind a wall): not a candidate.
          if (!(lengths[i] <= config_.object_radius)) continue;
          rs::Candidate c;
          c.id = static_cast<int>(q.candidates.size()) + 1;
          c.position = where[i];
          c.path_length = lengths[i];
          c.objects = {seen[i]->category};
          q.candidates.push_back(c);
        }
      }
      if (!q.candidates.empty()) {
        if (pictures) AddPicture(q, "objects", rs::PaintObjectPicture(picture_map, q.candidates, ctx.pose), ctx.step);
        const rs::Reply a = Ask(q);
        int kept = 0;
        for (const rs::Ranked& x : a.ranked) {
          if (kept >= config_.object_picks || x.score < config_.min_object_score) break;
          picks.push_back({false, q.candidates[static_cast<size_t>(x.id - 1)].position, Chance(x)});
          ++kept;
        }
      }
    }
    tour_ = Order(ctx, picks, keep_first);
  }

  // A picture for the request (when the backend wants it) and for picture_dir.
  void AddPicture(rs::Request& q, const std::string& name, const cv::Mat& img, int step) {
    std::vector<unsigned char> png = rs::EncodePng(img);
    if (!config_.picture_dir.empty()) {
      std::filesystem::create_directories(config_.picture_dir);
      const std::string path = config_.picture_dir + "/seed" + std::to_string(seed_) + "_step" + std::to_string(step) +
                               "_" + name + ".png";
      std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), static_cast<long>(png.size()));
    }
    if (reasoner_->wants_pictures()) q.pictures.push_back({name, std::move(png)});
  }

  // The TSP tour of the picks from the robot, on path lengths of the agent's map.
  // With `keep_first`, the tour starts at picks[0] (the goal already followed).
  std::vector<Stop> Order(const GoalContext& ctx, const std::vector<Stop>& picks, bool keep_first) const {
    if (picks.size() <= 1) return picks;
    if (keep_first) {
      std::vector<Stop> rest(picks.begin() + 1, picks.end());
      GoalContext from = ctx;
      from.pose.x = picks[0].position.x();
      from.pose.y = picks[0].position.y();
      std::vector<Stop> out{picks[0]};
      for (const Stop& s : Order(from, rest, false)) out.push_back(s);
      return out;
    }
    if (!config_.tsp) {
      // No tour: the nearest chosen point by path first, then the next nearest from the robot.
      std::vector<Eigen::Vector2d> where;
      for (const Stop& s : picks) where.push_back(s.position);
      const std::vector<double> d = ctx.path_lengths(Eigen::Vector2d(ctx.pose.x, ctx.pose.y), where);
      std::vector<size_t> order(picks.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&d](size_t a, size_t b) { return d[a] < d[b]; });
      std::vector<Stop> out;
      for (size_t i : order) out.push_back(picks[i]);
      return out;
    }
    std::vector<Eigen::Vector2d> points{Eigen::Vector2d(ctx.pose.x, ctx.pose.y)};
    std::vector<double> found{0.0};
    for (const Stop& s : picks) {
      points.push_back(s.position);
      found.push_back(std::max(0.0, s.found));
    }
    std::vector<std::vector<double>> cost;
    for (const Eigen::Vector2d& from : points) cost.push_back(ctx.path_lengths(from, points));
    for (size_t i = 0; i < cost.size(); ++i) cost[i][i] = 0.0;
    const Tour t = SolveSearchTour(cost, found);
    std::vector<Stop> out;
    for (size_t i = 1; i < t.order.size(); ++i) out.push_back(picks[static_cast<size_t>(t.order[i] - 1)]);
    return out;
  }

  MhrConfig config_;
  std::unique_ptr<rs::Reasoner> reasoner_;
  api::ObjectCategory target_ = api::ObjectCategory::kChair;
  uint64_t seed_ = 0;
  std::vector<api::RoomType> likely_;
  bool asked_rooms_ = false;
  bool force_ = false;
  std::vector<Stop> tour_;
  std::vector<Eigen::Vector2d> visited_points_;
  int last_room_ = -1;
  int last_decision_step_ = -1;
  double last_chance_ = -1.0;  // the chance of the goal Choose or SearchPoint last returned
  ReasoningStats stats_;
  std::shared_ptr<spdlog::logger> log_;
};

const ParamTable<MhrConfig>& MhrTable() {
  static const ParamTable<MhrConfig> t = [] {
    using M = MhrConfig;
    ParamTable<M> t;
    t.Add("reason_every", &M::reason_every, "steps between environment-level decisions when nothing else calls for one")
        .Add("max_candidates", &M::max_candidates, "frontiers (cheapest first) shown to the reasoner")
        .Add("frontier_picks", &M::frontier_picks, "frontiers kept from the environment level's ranking")
        .Add("keep_score", &M::keep_score, "a kept frontier scores at least this share of the best")
        .Add("switch_ratio", &M::switch_ratio,
             "the frontier followed stays first unless another scores this many times as much")
        .Add("object_picks", &M::object_picks, "object points kept from the object level (0: no object level)")
        .Add("min_object_score", &M::min_object_score, "the least score of a kept object")
        .Add("object_radius", &M::object_radius, "m: detected objects this near the robot are object-level candidates")
        .Add("min_object_confidence", &M::min_object_confidence, "summed detection scores of an object candidate")
        .Add("likely_mass", &M::likely_mass, "E_Q: the likeliest room types up to this probability")
        .Add("max_likely", &M::max_likely, "E_Q: at most this many room types")
        .Add("room_confidence", &M::room_confidence, "the EAM's type under the robot counts when this probable")
        .Add("picture_dir", &M::picture_dir, "a folder: every EAM and object picture drawn for a question is also written there")
        .Add("beyond_depth", &M::beyond_depth, "m into the unknown: the region behind a frontier that its value is read from")
        .Add("context_depth", &M::context_depth,
             "m: unknown cells this near a frontier, with no belief, continue its seen room")
        .Add("turn_cost", &M::turn_cost, "m a 30-degree turn to set off toward a frontier is worth")
        .Add("tsp", &M::tsp, "1: the chosen frontiers and object points in a TSP tour; 0: nearest by path first (the ablation)")
        .Add("text_only", &M::text_only,
             "1: the LLM ablation: the environment level only, frontiers as text (path length, objects near), no EAM "
             "rooms, pictures, commonsense or object level");
    return t;
  }();
  return t;
}

}  // namespace

std::unique_ptr<GoalSelector> MakeMhrSelector(const MhrConfig& config, std::unique_ptr<reasoning::Reasoner> reasoner) {
  ZSN_CHECK(reasoner != nullptr);
  return std::make_unique<MhrSelector>(config, std::move(reasoner));
}

// The strategy "eam-mhr" (zsn_part in CMakeLists.txt).
void RegisterMhrStrategy(StrategyRegistry& registry) {
  StrategyEntry e;
  e.name = "eam-mhr";
  e.summary =
      "the paper's agent: the Environmental Attributes Map and MLLM Hierarchical Reasoning (commonsense, environment "
      "and object levels) with a TSP tour; reasoner by name (" + rs::Backends().KnownNames() + ")";
  e.keeps_eam = true;
  e.params = api::MergeSpecs(MhrTable().Specs(), rs::ReasonerParams("embedded"));
  // Its own call gap, chosen on the procgen-val long episodes
  // (docs/reasoning.md): at least 50 frames apart, not eam-frontier's 25. Its
  // sampler is the EAM's (one step of 4 samples) since 2026-12-22, with the
  // model's answer on the seen cells (eam_seen_prediction): against the 5 DDIM
  // steps of 2 samples before, SUC at the episodes' ends +28.7 points, SPL
  // +0.5 [-1.9, +3.0] under three seeds, 1.25x Frontier's step against 1.43x
  // (results/reference/procgen-val-long-seeds).
  // Its window is centred on the robot and cells outside a call's window keep
  // their last belief: SPL +1.9 [+0.2, +3.7], SR +3.4 [+0.5, +6.6] (three
  // seeds), the learned map 58% of the oracle's gain over Frontier.
  e.eam_defaults = {{"diffusion_min_gap", 50}, {"eam_window_on_robot", 1}, {"eam_keep_beliefs", 1}};
  e.make = [](const Params& p) {
    const MhrConfig m = MhrTable().Bind(p);
    if (!(m.beyond_depth >= 0.0) || !(m.context_depth >= 0.0) || !(m.turn_cost >= 0.0)) {
      throw Error("eam-mhr: beyond_depth, context_depth and turn_cost must be >= 0");
    }
    if (m.reason_every < 1 || m.max_candidates < 1 || m.frontier_picks < 1 || m.max_likely < 1) {
      throw Error("eam-mhr: reason_every, max_candidates, frontier_picks and max_likely must be >= 1");
    }
    return MakeMhrSelector(m, rs::MakeReasoner(p));
  };
  registry.Add(std::move(e));
}

}  // namespace zsn::agent
