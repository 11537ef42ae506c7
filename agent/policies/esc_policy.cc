#include "agent/policies/esc_policy.h"

#include <algorithm>

#include "agent/policies/navigation_loop.h"
#include "agent/reasoning/commonsense.h"
#include "sim/api/error.h"

namespace zsn::agent {
namespace {

namespace rs = reasoning;

class EscSelector final : public GoalSelector {
 public:
  explicit EscSelector(const EscConfig& config)
      : config_(config),
        tables_(rs::CommonsenseTables::Shared(config.commonsense.empty() ? rs::kCommonsensePath : config.commonsense)) {
    if (!(config_.near_distance > 0.0)) throw Error("esc: near_distance must be > 0");
  }

  std::optional<size_t> Choose(const GoalContext& c) override {
    if (c.frontiers->empty()) return std::nullopt;
    double longest = 0.0;
    for (const Frontier& f : *c.frontiers) longest = std::max(longest, f.path_length);
    const int t = static_cast<int>(c.target);
    std::optional<size_t> best;
    double best_score = 0.0;
    for (size_t i = 0; i < c.frontiers->size(); ++i) {
      const Frontier& f = (*c.frontiers)[i];
      double s_obj = 0.0;
      std::vector<api::ObjectCategory> near;
      for (const ObjectHypothesis& h : c.objects->objects()) {
        if (h.category == c.target || h.confidence < config_.min_confidence) continue;
        if ((h.position.head<2>() - f.centroid).norm() > config_.near_distance) continue;
        s_obj = std::max(s_obj, tables_->Cooccurrence(h.category, c.target));
        near.push_back(h.category);
      }
      const std::vector<double> rooms = tables_->RoomsGivenObjects(near);
      double s_room = 0.0;
      for (int r = 0; r < static_cast<int>(rooms.size()); ++r) s_room += tables_->object_in_room[r][t] * rooms[r];
      const double d = longest > 0.0 ? f.path_length / longest : 0.0;
      const double score = config_.w_object * s_obj + config_.w_room * s_room - config_.w_distance * d +
                           (c.current == i ? config_.switch_margin : 0.0);
      if (!best || score > best_score) {
        best = i;
        best_score = score;
      }
    }
    return best;
  }

 private:
  EscConfig config_;
  std::shared_ptr<const rs::CommonsenseTables> tables_;
};

std::vector<ParamSpec> EscParams() {
  std::vector<ParamSpec> p = LoopParams();
  const EscConfig d;
  p.push_back({"w_object", d.w_object, "weight of the object rule (the target near objects it co-occurs with)"});
  p.push_back({"w_room", d.w_room, "weight of the room rule (the target in rooms that hold it, rooms guessed from objects)"});
  p.push_back({"w_distance", d.w_distance, "weight of the distance rule (path length over the longest candidate's)"});
  p.push_back({"near_distance", d.near_distance, "m: objects this near a frontier's centroid count for it"});
  p.push_back({"switch_margin", d.switch_margin, "score the current frontier is given over the others"});
  p.push_back({"object_confidence", d.min_confidence, "summed detection scores before an object counts as seen"});
  p.push_back({"commonsense", std::string(rs::kCommonsensePath), "the commonsense tables (zsonbench train commonsense)"});
  return p;
}

}  // namespace

std::unique_ptr<GoalSelector> MakeEscSelector(const EscConfig& config) { return std::make_unique<EscSelector>(config); }

void RegisterEscPolicies(PolicyRegistry& registry) {
  registry.Add({"esc", "ESC-style soft commonsense frontier scoring (Zhou et al. 2023): objects, guessed rooms, distance",
                EscParams(), [](const Params& p) {
                  const std::vector<ParamSpec> specs = EscParams();
                  EscConfig c;
                  c.w_object = Param(p, specs, "w_object");
                  c.w_room = Param(p, specs, "w_room");
                  c.w_distance = Param(p, specs, "w_distance");
                  c.near_distance = Param(p, specs, "near_distance");
                  c.switch_margin = Param(p, specs, "switch_margin");
                  c.min_confidence = Param(p, specs, "object_confidence");
                  c.commonsense = TextParam(p, specs, "commonsense");
                  return MakeNavigationLoop(LoopConfigFrom(p), MakeEscSelector(c));
                }});
}

}  // namespace zsn::agent
