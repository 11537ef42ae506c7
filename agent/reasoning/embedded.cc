#include "agent/reasoning/embedded.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agent/reasoning/registry.h"
#include "core/error.h"

namespace zsn::agent::reasoning {
namespace {

std::string Fixed(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

// Ranked best first (ties: the earlier candidate), with each one's chance
// where `chance` is given (else none).
Reply RankByScore(const Request& request, const std::vector<double>& score, const std::vector<double>& chance = {}) {
  std::vector<size_t> order(score.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return score[a] > score[b]; });
  Reply reply;
  for (size_t i : order) reply.ranked.push_back({request.candidates[i].id, score[i], chance.empty() ? -1.0 : chance[i]});
  return reply;
}

}  // namespace

std::unique_ptr<EmbeddedReasoner> EmbeddedReasoner::Make(const EmbeddedConfig& config) {
  return std::make_unique<EmbeddedReasoner>(CommonsenseTables::Shared(config.tables), config);
}

EmbeddedReasoner::EmbeddedReasoner(std::shared_ptr<const CommonsenseTables> tables, const EmbeddedConfig& config)
    : tables_(std::move(tables)), config_(config) {
  if (!(config_.distance_scale > 0.0)) throw Error("embedded reasoner: distance_scale must be > 0");
  if (!(config_.room_area > 0.0) || !(config_.unknown_room_area > 0.0) || !(config_.search_cost > 0.0)) {
    throw Error("embedded reasoner: room_area, unknown_room_area and search_cost must be > 0");
  }
  if (!(config_.unknown_floor >= 0.0 && config_.unknown_floor <= 1.0)) {
    throw Error("embedded reasoner: unknown_floor must be in [0, 1]");
  }
}

Reply EmbeddedReasoner::Ask(const Request& r) {
  const CommonsenseTables& t = *tables_;
  const api::ObjectCategory target = r.target;
  const std::string target_text(api::ObjectCategoryText(target));
  // P(target | room) under the room vector `rooms` (the prior when empty).
  auto value = [&](const std::vector<double>& rooms) {
    double v = 0.0;
    for (api::RoomType room : api::AllRoomTypes()) {
      const int i = static_cast<int>(room);
      v += t.ObjectInRoom(room, target) * (rooms.empty() ? t.room_prior[i] : rooms[i]);
    }
    return v;
  };
  auto decay = [&](const Candidate& c) { return std::exp(-std::max(0.0, c.path_length) / config_.distance_scale); };
  // The chance that the region behind a frontier holds the target: each
  // room type's area there makes n = 1 - exp(-A / room_area) rooms of it, the
  // unknown area's share of rooms A u / unknown_room_area rooms of any type,
  // each holding the target independently.
  auto found = [&](const Candidate& c) {
    auto miss = [](double p) { return std::log(1.0 - std::clamp(p, 0.0, 0.999)); };
    double log_none = c.beyond_unknown * config_.unknown_floor / config_.unknown_room_area * miss(value({}));
    for (api::RoomType room : api::AllRoomTypes()) {
      const double n = 1.0 - std::exp(-c.beyond[static_cast<size_t>(room)] / config_.room_area);
      log_none += n * miss(t.ObjectInRoom(room, target));
    }
    return 1.0 - std::exp(log_none);
  };
  auto index = [&](const Candidate& c) {
    return config_.search_cost / (config_.search_cost + std::max(0.0, c.path_length) + std::max(0.0, c.turn_cost));
  };
  std::vector<double> score;
  std::vector<double> chance;  // the tour's weights: what a frontier's region or an object's neighbourhood holds
  Reply reply;
  switch (r.question) {
    case Question::kRooms:
    case Question::kClassify: {
      const std::vector<double> p =
          r.question == Question::kRooms ? t.RoomsGivenObject(target) : t.RoomsGivenObjects(r.objects);
      for (const Candidate& c : r.candidates) score.push_back(c.room ? p[static_cast<int>(*c.room)] : 0.0);
      reply = RankByScore(r, score);
      if (!reply.ranked.empty()) {
        const Candidate* best = nullptr;
        for (const Candidate& c : r.candidates) best = c.id == reply.ranked[0].id ? &c : best;
        const std::string room = best && best->room ? std::string(api::RoomTypeText(*best->room)) : "?";
        reply.reason = r.question == Question::kRooms
                           ? "a " + target_text + " is most often in a " + room + " (P = " + Fixed(reply.ranked[0].score) + ")"
                           : "these objects most often make a " + room + " (P = " + Fixed(reply.ranked[0].score) + ")";
      }
      return reply;
    }
    case Question::kFrontiers:
      for (const Candidate& c : r.candidates) {
        if (c.beyond.size() == static_cast<size_t>(api::kNumRoomTypes)) {
          bool valid = std::isfinite(c.beyond_unknown) && c.beyond_unknown >= 0.0;
          for (double a : c.beyond) valid = valid && std::isfinite(a) && a >= 0.0;
          if (!valid) throw Error("embedded reasoner: frontier " + std::to_string(c.id) + "'s region has a negative or non-finite area");
          const double p = found(c);
          score.push_back(p * index(c));
          chance.push_back(p);
        } else {
          if (!c.beyond.empty()) throw Error("embedded reasoner: a candidate's beyond has " + std::to_string(c.beyond.size()) + " room types");
          score.push_back(value(c.rooms) * decay(c));
          chance.push_back(-1.0);  // the old rule's value is of the seen side: no chance of the region
        }
      }
      break;
    case Question::kObjects: {
      // The lift over the target's base rate: (P(t | o) - P(t)) / (1 - P(t)),
      // 0 for an object that says nothing about the target.
      const double base = value({});
      for (const Candidate& c : r.candidates) {
        double best = 0.0;
        for (api::ObjectCategory k : c.objects) best = std::max(best, t.Cooccurrence(k, target));
        score.push_back(std::max(0.0, best - base) / std::max(1e-9, 1.0 - base) * decay(c));
        chance.push_back(best);  // P(target near an object of this kind)
      }
      break;
    }
    case Question::kChooseText:
      for (const Candidate& c : r.candidates) {
        double best = value({});
        for (api::ObjectCategory k : c.objects) best = std::max(best, t.Cooccurrence(k, target));
        score.push_back(best * decay(c));
      }
      break;
  }
  reply = RankByScore(r, score, chance);
  if (!reply.ranked.empty()) {
    const int id = reply.ranked[0].id;
    const Candidate* c = nullptr;
    for (const Candidate& x : r.candidates) c = x.id == id ? &x : c;
    std::string why;
    if (r.question == Question::kFrontiers && !c->beyond.empty()) {
      why = "P(a " + target_text + " beyond it) = " + Fixed(found(*c));
    } else if (r.question == Question::kFrontiers) {
      why = "P(" + target_text + " | rooms there) = " + Fixed(value(c->rooms));
    } else {
      why = (r.question == Question::kObjects ? "lift of P(" : "P(") + target_text + " | objects there)" +
            (r.question == Question::kObjects ? " over its base rate = " : " = ") + Fixed(score[c - r.candidates.data()] / decay(*c));
    }
    reply.reason = std::string(r.question == Question::kObjects ? "object " : "frontier ") + std::to_string(id) + ": " +
                   why + ", " + Fixed(c->path_length) + " m away";
  }
  return reply;
}

Reply RandomReasoner::Ask(const Request& r) {
  std::vector<int> ids = CandidateIds(r);
  // Fisher-Yates with the episode's generator.
  for (size_t i = ids.size(); i > 1; --i) std::swap(ids[i - 1], ids[static_cast<size_t>(rng_.Int(0, static_cast<int>(i) - 1))]);
  Reply reply;
  for (size_t i = 0; i < ids.size(); ++i) {
    reply.ranked.push_back({ids[i], 1.0 - static_cast<double>(i) / static_cast<double>(ids.size())});
  }
  reply.reason = "a random order";
  return reply;
}


// The backends "embedded" and "random" (zsn_part in CMakeLists.txt).
void RegisterEmbeddedReasoners(BackendRegistry& registry) {
  static const api::ParamTable<EmbeddedConfig> table = [] {
    api::ParamTable<EmbeddedConfig> t;
    t.Add("commonsense_tables", &EmbeddedConfig::tables, "the embedded reasoner's tables")
        .Add("distance_scale", &EmbeddedConfig::distance_scale,
             "embedded: m at which a candidate's value falls to 1/e (without the region behind frontiers)")
        .Add("room_area", &EmbeddedConfig::room_area,
             "embedded: m^2 of a room type behind a frontier that make 1 - 1/e of a room of it")
        .Add("unknown_room_area", &EmbeddedConfig::unknown_room_area,
             "embedded: m^2 of unknown floor behind a frontier per room")
        .Add("unknown_floor", &EmbeddedConfig::unknown_floor,
             "embedded: the share of unknown area behind a frontier taken to be rooms")
        .Add("search_cost", &EmbeddedConfig::search_cost,
             "embedded: m of looking over a frontier's region once there (the search index's constant)");
    return t;
  }();
  registry.Add({"embedded",
                "the commonsense tables (co-occurrence, rooms) scoring each candidate by its chance against its cost; "
                "no network",
                table.Specs(),
                [](const api::Params& p) -> std::unique_ptr<Reasoner> { return EmbeddedReasoner::Make(table.Bind(p)); },
                false});
  registry.Add({"random", "the candidates in a random order from the episode's seed (the paper's Random ablation)", {},
                [](const api::Params&) -> std::unique_ptr<Reasoner> { return std::make_unique<RandomReasoner>(); },
                false});
}

}  // namespace zsn::agent::reasoning
