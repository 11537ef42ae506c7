#include "agent/policies/esc_policy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "agent/policies/navigation_loop.h"
#include "agent/policies/reasoner_params.h"
#include "agent/policies/strategies.h"
#include "agent/reasoning/registry.h"
#include "agent/reasoning/commonsense.h"
#include "core/error.h"
#include "core/log.h"

namespace zsn::agent {
namespace {

namespace rs = reasoning;
using Clock = std::chrono::steady_clock;

// Where the rules' probabilities come from.
class Commonsense {
 public:
  virtual ~Commonsense() = default;
  virtual void Reset(api::ObjectCategory /*target*/, uint64_t /*seed*/) {}
  // Called once per choice, before the queries below, with the target and
  // every category seen near a frontier.
  virtual void Prepare(api::ObjectCategory target, const std::vector<api::ObjectCategory>& near) = 0;
  // The object rule's score of an object seen near a frontier.
  virtual double Object(api::ObjectCategory k) = 0;
  // The room rule: sum_r P(target | r) P(r | near).
  virtual double Room(const std::vector<api::ObjectCategory>& near) = 0;
  virtual ReasoningStats stats() const { return {}; }
};

class TableCommonsense final : public Commonsense {
 public:
  explicit TableCommonsense(const std::string& path)
      : tables_(rs::CommonsenseTables::Shared(path.empty() ? rs::kCommonsensePath : path)) {}
  void Prepare(api::ObjectCategory target, const std::vector<api::ObjectCategory>&) override { target_ = target; }
  double Object(api::ObjectCategory k) override { return tables_->Cooccurrence(k, target_); }
  double Room(const std::vector<api::ObjectCategory>& near) override {
    const std::vector<double> rooms = tables_->RoomsGivenObjects(near);
    double s = 0.0;
    for (int r = 0; r < static_cast<int>(rooms.size()); ++r) s += tables_->object_in_room[r][static_cast<int>(target_)] * rooms[r];
    return s;
  }

 private:
  std::shared_ptr<const rs::CommonsenseTables> tables_;
  api::ObjectCategory target_ = api::ObjectCategory::kChair;
};

// The scores a reply gives the request's candidates, in [0, 1] (none for
// those it leaves out, for ids that are no candidate, or when it failed).
std::map<int, double> Scores(const rs::Request& request, const rs::Reply& reply) {
  std::map<int, double> s;
  if (reply.failed) return s;
  const std::vector<int> ids = rs::CandidateIds(request);
  for (const rs::Ranked& r : reply.ranked) {
    if (std::find(ids.begin(), ids.end(), r.id) != ids.end() && !s.count(r.id)) s[r.id] = std::isfinite(r.score) ? std::clamp(r.score, 0.0, 1.0) : 0.0;
  }
  return s;
}

class ReasonerCommonsense final : public Commonsense {
 public:
  explicit ReasonerCommonsense(std::unique_ptr<rs::Reasoner> reasoner)
      : reasoner_(std::move(reasoner)), log_(Log("reasoning")) {
    ZSN_CHECK(reasoner_ != nullptr);
  }

  void Reset(api::ObjectCategory target, uint64_t seed) override {
    target_ = target;
    seed_ = seed;
    reasoner_->Reset(seed);
    in_room_.clear();
    objects_.clear();
    rooms_given_.clear();
    stats_ = {};
    stats_.active = true;
  }

  void Prepare(api::ObjectCategory target, const std::vector<api::ObjectCategory>& near) override {
    if (target != target_) Reset(target, seed_);
    if (in_room_.empty()) {
      rs::Request q = Question(rs::Question::kRooms);
      q.candidates = rs::RoomCandidates();
      const std::map<int, double> s = Scores(q, Ask(q));
      in_room_.assign(api::kNumRoomTypes, 0.0);
      for (const auto& [id, v] : s) in_room_[id] = v;
    }
    rs::Request q = Question(rs::Question::kObjects);
    for (api::ObjectCategory k : near) {
      if (objects_.count(k) || std::any_of(q.candidates.begin(), q.candidates.end(),
                                           [&](const rs::Candidate& c) { return c.id == static_cast<int>(k); })) {
        continue;
      }
      rs::Candidate c;
      c.id = static_cast<int>(k);
      c.objects = {k};
      q.candidates.push_back(c);
    }
    if (q.candidates.empty()) return;
    const std::map<int, double> s = Scores(q, Ask(q));
    for (const rs::Candidate& c : q.candidates) objects_[c.objects[0]] = s.count(c.id) ? s.at(c.id) : 0.0;
  }

  double Object(api::ObjectCategory k) override { return objects_.count(k) ? objects_.at(k) : 0.0; }

  double Room(const std::vector<api::ObjectCategory>& near) override {
    std::vector<api::ObjectCategory> key = near;
    std::sort(key.begin(), key.end());
    key.erase(std::unique(key.begin(), key.end()), key.end());
    auto it = rooms_given_.find(key);
    if (it == rooms_given_.end()) it = rooms_given_.emplace(key, RoomsGiven(key)).first;
    double s = 0.0;
    for (int r = 0; r < api::kNumRoomTypes; ++r) s += in_room_[r] * it->second[r];
    return s;
  }

  ReasoningStats stats() const override { return stats_; }

 private:
  rs::Request Question(rs::Question question) const {
    rs::Request q;
    q.question = question;
    q.target = target_;
    return q;
  }

  rs::Reply Ask(const rs::Request& q) {
    const auto t0 = Clock::now();
    rs::Reply r = AskCounted(*reasoner_, q, &stats_, *log_, "esc ");
    stats_.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }

  // P(r | these objects), normalised; uniform with none or when the reply says nothing.
  std::vector<double> RoomsGiven(const std::vector<api::ObjectCategory>& objects) {
    std::vector<double> p(api::kNumRoomTypes, 0.0);
    if (!objects.empty()) {
      rs::Request q = Question(rs::Question::kClassify);
      q.objects = objects;
      q.candidates = rs::RoomCandidates();
      for (const auto& [id, v] : Scores(q, Ask(q))) p[id] = v;
    }
    double sum = 0.0;
    for (double v : p) sum += v;
    for (double& v : p) v = sum > 0.0 ? v / sum : 1.0 / api::kNumRoomTypes;
    return p;
  }

  std::unique_ptr<rs::Reasoner> reasoner_;
  std::shared_ptr<spdlog::logger> log_;
  api::ObjectCategory target_ = api::ObjectCategory::kChair;
  uint64_t seed_ = 0;
  std::vector<double> in_room_;  // the kRooms reply per room type; empty: not asked yet this episode
  std::map<api::ObjectCategory, double> objects_;
  std::map<std::vector<api::ObjectCategory>, std::vector<double>> rooms_given_;
  ReasoningStats stats_;
};

class EscSelector final : public GoalSelector {
 public:
  EscSelector(const EscConfig& config, std::unique_ptr<Commonsense> commonsense)
      : config_(config), commonsense_(std::move(commonsense)) {
    if (!(config_.near_distance > 0.0)) throw Error("esc: near_distance must be > 0");
  }

  void Reset(api::ObjectCategory target, uint64_t seed) override { commonsense_->Reset(target, seed); }

  std::optional<size_t> Choose(const GoalContext& c) override {
    if (c.frontiers->empty()) return std::nullopt;
    double longest = 0.0;
    for (const Frontier& f : *c.frontiers) longest = std::max(longest, f.path_length);
    // The objects seen near each frontier (the same category may appear more than once).
    std::vector<std::vector<api::ObjectCategory>> near(c.frontiers->size());
    std::vector<api::ObjectCategory> all;
    for (size_t i = 0; i < c.frontiers->size(); ++i) {
      for (const ObjectHypothesis& h : c.objects->objects()) {
        if (h.category == c.target || h.confidence < config_.min_confidence) continue;
        if ((h.position.head<2>() - (*c.frontiers)[i].centroid).norm() > config_.near_distance) continue;
        near[i].push_back(h.category);
        all.push_back(h.category);
      }
    }
    commonsense_->Prepare(c.target, all);
    std::optional<size_t> best;
    double best_score = 0.0;
    for (size_t i = 0; i < c.frontiers->size(); ++i) {
      double s_obj = 0.0;
      for (api::ObjectCategory k : near[i]) s_obj = std::max(s_obj, commonsense_->Object(k));
      const double s_room = commonsense_->Room(near[i]);
      const double d = longest > 0.0 ? (*c.frontiers)[i].path_length / longest : 0.0;
      const double score = config_.w_object * s_obj + config_.w_room * s_room - config_.w_distance * d +
                           (c.current == i ? config_.switch_margin : 0.0);
      if (!best || score > best_score) {
        best = i;
        best_score = score;
      }
    }
    return best;
  }

  ReasoningStats reasoning() const override { return commonsense_->stats(); }

 private:
  EscConfig config_;
  std::unique_ptr<Commonsense> commonsense_;
};

const ParamTable<EscConfig>& EscTable() {
  static const ParamTable<EscConfig> t = [] {
    using E = EscConfig;
    ParamTable<E> t;
    t.Add("w_object", &E::w_object, "weight of the object rule (the target near objects it co-occurs with)")
        .Add("w_room", &E::w_room, "weight of the room rule (the target in rooms that hold it, rooms guessed from objects)")
        .Add("w_distance", &E::w_distance, "weight of the distance rule (path length over the longest candidate's)")
        .Add("near_distance", &E::near_distance, "m: objects this near a frontier's centroid count for it")
        .Add("switch_margin", &E::switch_margin, "score the current frontier is given over the others")
        .Add("object_confidence", &E::min_confidence, "summed detection scores before an object counts as seen");
    return t;
  }();
  return t;
}

}  // namespace

std::unique_ptr<GoalSelector> MakeEscSelector(const EscConfig& config) {
  return std::make_unique<EscSelector>(config, std::make_unique<TableCommonsense>(config.commonsense));
}

std::unique_ptr<GoalSelector> MakeEscSelector(const EscConfig& config, std::unique_ptr<reasoning::Reasoner> reasoner) {
  return std::make_unique<EscSelector>(config, std::make_unique<ReasonerCommonsense>(std::move(reasoner)));
}

// The strategy "esc" (zsn_part in CMakeLists.txt).
void RegisterEscStrategy(StrategyRegistry& registry) {
  registry.Add({"esc",
                "ESC-style soft commonsense frontier scoring (Zhou et al. 2023): objects, guessed rooms, distance; the "
                "probabilities from the commonsense tables or a reasoner by name",
                false,
                api::MergeSpecs(EscTable().Specs(),
                                rs::ReasonerParams("tables", "tables (the rules over the commonsense tables, read "
                                                             "directly) or a reasoner asked for them")),
                {}, [](const Params& p) {
                  EscConfig c = EscTable().Bind(p);
                  c.commonsense = p.at("commonsense_tables").text();  // the embedded reasoner's flag
                  const std::string backend = p.at("reasoner").text();
                  if (backend == "tables") return MakeEscSelector(c);
                  if (!rs::Backends().Find(backend)) {
                    throw Error("esc: unknown reasoner \"" + backend + "\" (known: tables, " + rs::Backends().KnownNames() + ")");
                  }
                  return MakeEscSelector(c, rs::MakeReasoner(p));
                }});
}

}  // namespace zsn::agent
