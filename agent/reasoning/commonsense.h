// Commonsense counted from real data, for the embedded reasoner: how often a
// room of each type holds each object category, how common each room type
// is, and which categories appear together in one room.
//
// Counted by `zsonbench train commonsense` (agent/reasoning/training) from the
// real MP3D rooms of the train split (../shared/data/mp3d-rooms, mpcat40) and
// ProcTHOR's placement ratings (never / sometimes / often for kitchens,
// living rooms, bedrooms, bathrooms); where both rate a pair the probability
// is their mean. The committed agent/reasoning/models/commonsense.json is
// what the agent reads.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/taxonomy.h"

namespace zsn::agent::reasoning {

struct CommonsenseTables {
  // P(room type): the share of counted rooms (api::kNumRoomTypes).
  std::vector<double> room_prior;
  // P(category present | room type): [room][category].
  std::vector<std::vector<double>> object_in_room;
  // P(b present in a room | a present in it): [a][b] (api::kNumObjectCategories squared).
  std::vector<std::vector<double>> cooccurrence;
  // Rooms counted per type (MP3D), for the record.
  std::vector<int> rooms_counted;
  std::string sources;  // what was counted

  double ObjectInRoom(api::RoomType room, api::ObjectCategory k) const {
    return object_in_room[static_cast<int>(room)][static_cast<int>(k)];
  }
  double Cooccurrence(api::ObjectCategory a, api::ObjectCategory b) const {
    return cooccurrence[static_cast<int>(a)][static_cast<int>(b)];
  }
  // P(room | category present) by Bayes' rule over the room prior; sums to 1.
  std::vector<double> RoomsGivenObject(api::ObjectCategory k) const;
  // P(room | these categories present), naive Bayes (absent ones ignored); sums to 1.
  std::vector<double> RoomsGivenObjects(const std::vector<api::ObjectCategory>& objects) const;

  std::string ToJson() const;
  // Errors name `where` and the key (sizes, probabilities outside [0, 1]).
  static CommonsenseTables FromJson(const std::string& text, const std::string& where);
  static CommonsenseTables Load(const std::string& path);
  // Loaded once per path for the whole process (thread-safe), then shared.
  static std::shared_ptr<const CommonsenseTables> Shared(const std::string& path);
};

// The committed tables' path (relative to the repository root, where the tools run).
inline constexpr const char* kCommonsensePath = "agent/reasoning/models/commonsense.json";

}  // namespace zsn::agent::reasoning
