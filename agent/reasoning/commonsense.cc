#include "agent/reasoning/commonsense.h"

#include "core/shipped.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_io.h"

namespace zsn::agent::reasoning {
namespace {

using nlohmann::json;
constexpr int kRooms = api::kNumRoomTypes;
constexpr int kObjects = api::kNumObjectCategories;

std::vector<double> Normalised(std::vector<double> v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  if (sum <= 0.0) return std::vector<double>(v.size(), 1.0 / static_cast<double>(v.size()));
  for (double& x : v) x /= sum;
  return v;
}


}  // namespace

std::vector<double> CommonsenseTables::RoomsGivenObject(api::ObjectCategory k) const {
  return RoomsGivenObjects({k});
}

std::vector<double> CommonsenseTables::RoomsGivenObjects(const std::vector<api::ObjectCategory>& objects) const {
  std::vector<double> log_p(kRooms);
  for (int r = 0; r < kRooms; ++r) {
    log_p[r] = std::log(std::max(room_prior[r], 1e-9));
    for (api::ObjectCategory k : objects) log_p[r] += std::log(std::max(object_in_room[r][static_cast<int>(k)], 1e-6));
  }
  double best = log_p[0];
  for (double x : log_p) best = std::max(best, x);
  std::vector<double> p(kRooms);
  for (int r = 0; r < kRooms; ++r) p[r] = std::exp(log_p[r] - best);
  return Normalised(p);
}

std::string CommonsenseTables::ToJson() const {
  json rooms = json::object();
  for (api::RoomType r : api::AllRoomTypes()) {
    const int i = static_cast<int>(r);
    json objects = json::object();
    for (api::ObjectCategory k : api::AllObjectCategories()) {
      objects[std::string(api::ObjectCategoryName(k))] = std::round(object_in_room[i][static_cast<int>(k)] * 1e4) / 1e4;
    }
    rooms[std::string(api::RoomTypeName(r))] = {{"prior", std::round(room_prior[i] * 1e4) / 1e4},
                                                {"rooms_counted", rooms_counted[i]},
                                                {"objects", objects}};
  }
  json cooc = json::object();
  for (api::ObjectCategory a : api::AllObjectCategories()) {
    json row = json::object();
    for (api::ObjectCategory b : api::AllObjectCategories()) {
      row[std::string(api::ObjectCategoryName(b))] = std::round(Cooccurrence(a, b) * 1e4) / 1e4;
    }
    cooc[std::string(api::ObjectCategoryName(a))] = row;
  }
  json j = {{"sources", sources}, {"rooms", rooms}, {"cooccurrence", cooc}};
  return j.dump(1) + "\n";
}

CommonsenseTables CommonsenseTables::FromJson(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw FormatError(where + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object() || !j.contains("rooms") || !j["rooms"].is_object() || !j.contains("cooccurrence") ||
      !j["cooccurrence"].is_object()) {
    throw FormatError(where + ": wanted an object with \"rooms\" and \"cooccurrence\"");
  }
  CommonsenseTables t;
  t.sources = j.value("sources", "");
  t.room_prior.assign(kRooms, 0.0);
  t.rooms_counted.assign(kRooms, 0);
  t.object_in_room.assign(kRooms, std::vector<double>(kObjects, 0.0));
  t.cooccurrence.assign(kObjects, std::vector<double>(kObjects, 0.0));
  auto probability = [&](const json& v, const std::string& at) {
    if (!v.is_number()) throw FormatError(where + ": " + at + ": not a number");
    const double x = v.get<double>();
    if (!(x >= 0.0 && x <= 1.0)) throw FormatError(where + ": " + at + ": " + std::to_string(x) + " is not in [0, 1]");
    return x;
  };
  for (api::RoomType r : api::AllRoomTypes()) {
    const std::string name(api::RoomTypeName(r));
    if (!j["rooms"].contains(name)) throw FormatError(where + ": rooms." + name + " is missing");
    const json& room = j["rooms"][name];
    const int i = static_cast<int>(r);
    t.room_prior[i] = probability(room.value("prior", json()), "rooms." + name + ".prior");
    t.rooms_counted[i] = room.value("rooms_counted", 0);
    if (!room.contains("objects") || !room["objects"].is_object()) {
      throw FormatError(where + ": rooms." + name + ".objects is missing");
    }
    for (api::ObjectCategory k : api::AllObjectCategories()) {
      const std::string o(api::ObjectCategoryName(k));
      if (!room["objects"].contains(o)) throw FormatError(where + ": rooms." + name + ".objects." + o + " is missing");
      t.object_in_room[i][static_cast<int>(k)] = probability(room["objects"][o], "rooms." + name + ".objects." + o);
    }
  }
  for (api::ObjectCategory a : api::AllObjectCategories()) {
    const std::string an(api::ObjectCategoryName(a));
    if (!j["cooccurrence"].contains(an)) throw FormatError(where + ": cooccurrence." + an + " is missing");
    for (api::ObjectCategory b : api::AllObjectCategories()) {
      const std::string bn(api::ObjectCategoryName(b));
      const json& row = j["cooccurrence"][an];
      if (!row.contains(bn)) throw FormatError(where + ": cooccurrence." + an + "." + bn + " is missing");
      t.cooccurrence[static_cast<int>(a)][static_cast<int>(b)] = probability(row[bn], "cooccurrence." + an + "." + bn);
    }
  }
  t.room_prior = Normalised(t.room_prior);
  return t;
}

CommonsenseTables CommonsenseTables::Load(const std::string& path) {
  const std::string found = api::ShippedPath(path);
  return FromJson(api::ReadFile(found), found);
}

std::shared_ptr<const CommonsenseTables> CommonsenseTables::Shared(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const CommonsenseTables>> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(path);
  if (it == loaded.end()) it = loaded.emplace(path, std::make_shared<CommonsenseTables>(Load(path))).first;
  return it->second;
}

}  // namespace zsn::agent::reasoning
