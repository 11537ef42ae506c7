#include "agent/reasoning/training/count_commonsense.h"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "agent/sbert/rooms.h"
#include "core/error.h"
#include "core/file_io.h"

namespace zsn::agent::reasoning {
namespace {

using nlohmann::json;
constexpr int kRooms = api::kNumRoomTypes;
constexpr int kObjects = api::kNumObjectCategories;
// Pseudo-rooms of the overall frequency added to each count (types with few
// rooms lean on how common the category is anywhere).
constexpr double kPseudoRooms = 2.0;

// Room types without MP3D train rooms and the type whose rooms they read: a
// toilet (WC) is furnished as a bathroom, a balcony as an "other" room.
const std::pair<api::RoomType, api::RoomType> kBackoff[] = {{api::RoomType::kToilet, api::RoomType::kBathroom},
                                                            {api::RoomType::kBalcony, api::RoomType::kOther}};

// ProcTHOR's ratings as probabilities of presence (the furniture priors' reading).
double RatingProbability(int rating) { return rating >= 2 ? 0.8 : rating == 1 ? 0.3 : 0.0; }

}  // namespace

CommonsenseTables CountCommonsense(const std::string& data_dir) {
  const std::string mp3d = data_dir + "/mp3d-rooms/mp3d_rooms_mpcat40_train.jsonl";
  const sbert::RoomData data = sbert::ReadRoomSamples(mp3d);
  std::vector<int> count(kRooms, 0), occurs(kObjects, 0);
  std::vector<std::vector<int>> present(kRooms, std::vector<int>(kObjects, 0));
  std::vector<std::vector<int>> both(kObjects, std::vector<int>(kObjects, 0));
  int total = 0;
  for (const sbert::RoomSample& s : data.samples) {
    std::set<int> seen;
    for (const std::string& o : s.objects) {
      if (const auto k = api::ObjectFromMpcat40(o)) seen.insert(static_cast<int>(*k));
    }
    const int r = static_cast<int>(s.room);
    ++count[r];
    ++total;
    for (int a : seen) {
      ++present[r][a];
      ++occurs[a];
      for (int b : seen) ++both[a][b];
    }
  }
  if (total == 0) throw FormatError(mp3d + ": no room with a known label");
  CommonsenseTables t;
  t.rooms_counted = count;
  t.room_prior.assign(kRooms, 0.0);
  for (int r = 0; r < kRooms; ++r) t.room_prior[r] = (count[r] + 1.0) / (total + kRooms);
  std::vector<double> overall(kObjects);
  for (int k = 0; k < kObjects; ++k) overall[k] = (occurs[k] + 0.5) / (total + 1.0);
  t.object_in_room.assign(kRooms, std::vector<double>(kObjects, 0.0));
  std::string borrowed;
  for (int r = 0; r < kRooms; ++r) {
    // A type the MP3D train rooms never show reads the rooms of its nearest type.
    int from = r;
    if (count[r] == 0) {
      for (const auto& [type, nearest] : kBackoff) {
        if (static_cast<int>(type) == r) from = static_cast<int>(nearest);
      }
      if (from != r) {
        borrowed += std::string(borrowed.empty() ? "" : ", ") + std::string(api::RoomTypeName(static_cast<api::RoomType>(r))) +
                    " from " + std::string(api::RoomTypeName(static_cast<api::RoomType>(from)));
      }
    }
    for (int k = 0; k < kObjects; ++k) {
      t.object_in_room[r][k] = (present[from][k] + kPseudoRooms * overall[k]) / (count[from] + kPseudoRooms);
    }
  }
  // ProcTHOR: the highest rating among the types of a category, per rated room.
  const std::string pt = data_dir + "/procthor/placement-annotations.json";
  json placement;
  try {
    placement = json::parse(api::ReadFile(pt));
  } catch (const json::exception& e) {
    throw FormatError(pt + ": not JSON (" + e.what() + ")");
  }
  const std::pair<api::RoomType, const char*> keys[] = {{api::RoomType::kKitchen, "inKitchens"},
                                                        {api::RoomType::kLivingRoom, "inLivingRooms"},
                                                        {api::RoomType::kBedroom, "inBedrooms"},
                                                        {api::RoomType::kBathroom, "inBathrooms"}};
  int rated = 0;
  for (const auto& [room, key] : keys) {
    if (!placement.contains(key) || !placement[key].is_object()) throw FormatError(pt + ": \"" + key + "\" is missing");
    std::vector<int> best(kObjects, -1);
    for (const auto& [type, rating] : placement[key].items()) {
      const auto k = api::ObjectFromProcthor(type);
      if (!k || !rating.is_number_integer()) continue;
      best[static_cast<int>(*k)] = std::max(best[static_cast<int>(*k)], rating.get<int>());
    }
    const int r = static_cast<int>(room);
    for (int k = 0; k < kObjects; ++k) {
      if (best[k] < 0) continue;
      t.object_in_room[r][k] = 0.5 * (t.object_in_room[r][k] + RatingProbability(best[k]));
      ++rated;
    }
  }
  t.cooccurrence.assign(kObjects, std::vector<double>(kObjects, 0.0));
  for (int a = 0; a < kObjects; ++a) {
    for (int b = 0; b < kObjects; ++b) {
      t.cooccurrence[a][b] = a == b ? 1.0 : (both[a][b] + kPseudoRooms * overall[b]) / (occurs[a] + kPseudoRooms);
    }
  }
  t.sources = "mp3d_rooms_mpcat40_train.jsonl: " + std::to_string(total) + " rooms (" +
              std::to_string(data.unmapped.size()) + " labels without a room type skipped); " +
              "procthor placement-annotations.json: " + std::to_string(rated) +
              " (room, category) ratings averaged in; P(object | room) smoothed with " +
              std::to_string(static_cast<int>(kPseudoRooms)) + " pseudo-rooms of the overall frequency" +
              (borrowed.empty() ? std::string() : "; types without rooms read their nearest: " + borrowed);
  return t;
}

}  // namespace zsn::agent::reasoning
