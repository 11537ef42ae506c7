// The embedded reasoner (backend "embedded", the default): no network,
// deterministic, answers in microseconds from commonsense counted on real
// data (agent/reasoning/commonsense.h) and the EAM's beliefs in the request:
//   kRooms      P(room | target) by Bayes' rule;
//   kFrontiers  with the region behind each frontier (Candidate::beyond):
//               the chance that it holds the target,
//                 p = 1 - prod over rooms (1 - P(target | room))^n_room
//                       * (1 - P(target))^n_unknown,
//               n_room = 1 - exp(-A_room / room_area) rooms of each type
//               (A: its m^2 there; a few m^2 of a type is about one room of
//               it), n_unknown = A_unknown * unknown_floor / unknown_room_area
//               rooms of any type (P(target): the prior over rooms), against
//               the way there:
//                 score = p * search_cost / (search_cost + path + turns),
//               the index that orders a sequential search by least expected
//               time (chance found over the cost of looking, search_cost
//               being the m of looking around a region once there);
//               without it (no EAM) the older rule: sum over rooms
//               P(target | room) * P(room at the frontier) (the prior where
//               the EAM knows nothing), times exp(-path / distance_scale);
//   kObjects    how much the object raises the odds of the target in its
//               room: (P(target | object) - P(target)) / (1 - P(target)), 0
//               when it does not, times the same decay;
//   kClassify   naive Bayes over the listed objects;
//   kChooseText the best P(target | object) over the objects seen near a
//               frontier (the target's base rate when none), times the decay.
// Scores are these values themselves (in [0, 1]), so thresholds on them mean
// probabilities.
#pragma once

#include <memory>
#include <string>

#include "agent/reasoning/commonsense.h"
#include "agent/reasoning/reasoner.h"
#include "core/rng.h"

namespace zsn::agent::reasoning {

struct EmbeddedConfig {
  std::string tables = kCommonsensePath;  // the commonsense tables
  double distance_scale = 15.0;           // m: a candidate this much farther is worth 1/e as much
  double room_area = 4.0;                 // m^2 of a room type behind a frontier: 1 - 1/e of a room of it
  double unknown_room_area = 12.0;        // m^2 of unknown floor per room
  double unknown_floor = 0.5;             // the share of unknown area taken to be rooms
  double search_cost = 20.0;              // m: the cost of looking over a frontier's region once there (tuned on procgen-val: docs/reasoning.md)
};

class EmbeddedReasoner final : public Reasoner {
 public:
  // Loads the tables once per process and path.
  static std::unique_ptr<EmbeddedReasoner> Make(const EmbeddedConfig& config);
  EmbeddedReasoner(std::shared_ptr<const CommonsenseTables> tables, const EmbeddedConfig& config);
  Reply Ask(const Request& request) override;
  std::string name() const override { return "embedded"; }
  bool gives_chances() const override { return true; }  // for frontiers with regions and for objects
  const CommonsenseTables& tables() const { return *tables_; }

 private:
  std::shared_ptr<const CommonsenseTables> tables_;
  EmbeddedConfig config_;
};

// The paper's "Random" ablation (backend "random"): the candidates in a
// random order, from the episode's seed.
class RandomReasoner final : public Reasoner {
 public:
  void Reset(uint64_t seed) override { rng_ = Rng(seed ^ 0x9e3779b97f4a7c15ULL); }
  Reply Ask(const Request& request) override;
  std::string name() const override { return "random"; }

 private:
  Rng rng_{0};
};

}  // namespace zsn::agent::reasoning
