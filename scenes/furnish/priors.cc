#include "scenes/furnish/priors.h"

#include "core/shipped.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scenes/layout/file_io.h"
#include "core/error.h"


namespace zsn::scenes {
namespace {

using nlohmann::json;
using api::ObjectCategory;
using api::RoomType;
using O = ObjectCategory;
using R = RoomType;

// The furniture catalogue: each piece, the ProcTHOR type that rates and sizes it
// (empty: none), its category, its size when ProcTHOR has none, its placement,
// and the rooms for which it stands for its MP3D category (empty: all rooms).
struct CatalogEntry {
  const char* asset;
  const char* procthor;
  ObjectCategory category;
  Vec3 size;
  Placement placement;
  int max_count;
  std::vector<RoomType> mp3d_rooms;
  const char* on = "";
  // The MP3D category counted for it, when its own is not an MP3D one.
  std::optional<ObjectCategory> mp3d_as = std::nullopt;
};

const std::vector<CatalogEntry>& Catalog() {
  static const std::vector<CatalogEntry> c = {
      {"Bed", "Bed", O::kBed, {1.4, 2.0, 0.6}, Placement::kWall, 1, {}},
      {"Sofa", "Sofa", O::kSofa, {2.0, 0.9, 0.85}, Placement::kWall, 1, {}},
      {"ArmChair", "ArmChair", O::kChair, {0.9, 0.85, 0.9}, Placement::kCorner, 2, {R::kLivingRoom}},
      {"Chair", "Chair", O::kChair, {0.48, 0.54, 0.88}, Placement::kWall, 4,
       {R::kDiningRoom, R::kKitchen, R::kOffice, R::kBedroom, R::kHallway, R::kEntryway, R::kBalcony, R::kOther}},
      {"DiningTable", "DiningTable", O::kTable, {1.4, 0.9, 0.76}, Placement::kMiddle, 1, {R::kDiningRoom, R::kKitchen}},
      {"Desk", "Desk", O::kTable, {1.3, 0.62, 0.76}, Placement::kWall, 1, {R::kOffice, R::kBedroom}},
      {"CoffeeTable", "CoffeeTable", O::kTable, {1.1, 0.6, 0.44}, Placement::kMiddle, 1, {R::kLivingRoom}},
      {"SideTable", "SideTable", O::kTable, {0.55, 0.4, 0.6}, Placement::kWall, 2,
       {R::kHallway, R::kEntryway, R::kBathroom, R::kToilet, R::kCloset, R::kLaundry, R::kBalcony, R::kStairs,
        R::kGarage, R::kOther}},
      {"Dresser", "Dresser", O::kChestOfDrawers, {1.1, 0.5, 0.95}, Placement::kWall, 1, {}},
      {"TVStand", "TVStand", O::kCabinet, {1.2, 0.45, 0.55}, Placement::kWall, 1, {R::kLivingRoom, R::kBedroom}},
      {"Cabinet", "", O::kCabinet, {0.8, 0.45, 0.9}, Placement::kWall, 2,
       {R::kKitchen, R::kBathroom, R::kToilet, R::kHallway, R::kOffice, R::kLaundry, R::kDiningRoom, R::kCloset,
        R::kEntryway, R::kGarage, R::kOther}},
      {"Television", "Television", O::kTvMonitor, {1.1, 0.12, 0.65}, Placement::kOnTop, 1, {}, "TVStand"},
      {"HousePlant", "HousePlant", O::kPlant, {0.4, 0.4, 0.9}, Placement::kCorner, 2, {}},
      {"Toilet", "Toilet", O::kToilet, {0.45, 0.7, 0.75}, Placement::kWall, 1, {}},
      {"Vanity", "", O::kSink, {0.7, 0.5, 0.85}, Placement::kWall, 1,
       {R::kBathroom, R::kToilet, R::kLaundry, R::kBedroom, R::kOther}},
      {"KitchenSink", "Sink", O::kSink, {0.8, 0.6, 0.9}, Placement::kWall, 1, {R::kKitchen}},
      {"Bathtub", "", O::kBathtub, {1.6, 0.75, 0.55}, Placement::kWall, 1, {}},
      {"ShowerCabin", "ShowerHead", O::kShower, {0.9, 0.9, 2.0}, Placement::kCorner, 1, {}},
      {"CounterTop", "CounterTop", O::kCounter, {2.0, 0.62, 0.92}, Placement::kWall, 1, {}},
      {"Fridge", "Fridge", O::kRefrigerator, {0.75, 0.7, 1.8}, Placement::kWall, 1, {R::kKitchen}, "", O::kAppliances},
      {"Stove", "", O::kStove, {0.6, 0.6, 0.9}, Placement::kWall, 1, {R::kKitchen}, "", O::kAppliances},
      {"WashingMachine", "WashingMachine", O::kWashingMachine, {0.6, 0.6, 0.85}, Placement::kWall, 1, {R::kLaundry}, "", O::kAppliances},
      {"FloorLamp", "FloorLamp", O::kLighting, {0.45, 0.45, 1.7}, Placement::kCorner, 2, {}},
      {"ShelvingUnit", "ShelvingUnit", O::kShelving, {0.9, 0.35, 1.6}, Placement::kWall, 2, {}},
      {"Painting", "Painting", O::kPicture, {0.8, 0.04, 0.6}, Placement::kOnWall, 3, {}},
      {"Mirror", "", O::kMirror, {0.6, 0.03, 0.8}, Placement::kOnWall, 1, {}},
      {"GarbageCan", "GarbageCan", O::kGarbageCan, {0.35, 0.35, 0.55}, Placement::kCorner, 1, {R::kCount}},
      {"Stool", "Stool", O::kStool, {0.4, 0.4, 0.65}, Placement::kWall, 2, {}},
      {"Fireplace", "", O::kFireplace, {1.4, 0.5, 1.1}, Placement::kWall, 1, {}},
      {"Bench", "", O::kSeating, {1.2, 0.4, 0.45}, Placement::kWall, 1, {}},
      {"Wardrobe", "", O::kFurniture, {1.2, 0.6, 2.0}, Placement::kWall, 1, {}},
      {"LaundryHamper", "LaundryHamper", O::kClothes, {0.5, 0.4, 0.7}, Placement::kCorner, 1, {}},
      {"Towel", "", O::kTowel, {0.5, 0.05, 0.8}, Placement::kOnWall, 1, {}},
  };
  return c;
}

// ProcTHOR's room rating keys.
const std::vector<std::pair<RoomType, const char*>> kProcthorRooms = {
    {R::kKitchen, "inKitchens"}, {R::kLivingRoom, "inLivingRooms"}, {R::kBedroom, "inBedrooms"},
    {R::kBathroom, "inBathrooms"}};

double RatingProbability(int rating) { return rating >= 2 ? 0.8 : rating == 1 ? 0.3 : 0.0; }

json ReadJson(const std::string& path) {
  try {
    return json::parse(ReadFile(path));
  } catch (const json::exception& e) {
    throw FormatError(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace

FurniturePriors ComputePriors(const std::string& data_dir) {
  const std::string pt = data_dir + "/procthor/";
  const json placement = ReadJson(pt + "placement-annotations.json");
  const json assets = ReadJson(pt + "asset-database.json");
  const json receptacles = ReadJson(pt + "receptacles.json");

  // MP3D train: share of rooms of each canonical type that hold each category.
  std::map<RoomType, int> rooms_of_type;
  std::map<std::pair<RoomType, ObjectCategory>, int> holding;
  const std::string mp3d = data_dir + "/mp3d-rooms/mp3d_rooms_mpcat40_train.jsonl";
  std::istringstream lines(ReadFile(mp3d));
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty()) continue;
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {
      throw FormatError(mp3d + ":" + std::to_string(number) + ": not valid JSON: " + e.what());
    }
    if (!j.contains("room") || !j.contains("objects")) {
      throw FormatError(mp3d + ":" + std::to_string(number) + ": expected keys 'room' and 'objects'");
    }
    const auto type = api::RoomTypeFromMp3dLabel(j["room"].get<std::string>());
    if (!type) continue;
    ++rooms_of_type[*type];
    std::set<ObjectCategory> present;
    for (const auto& o : j["objects"]) {
      if (const auto c = api::ObjectFromMpcat40(o.get<std::string>())) present.insert(*c);
    }
    for (ObjectCategory c : present) ++holding[{*type, c}];
  }

  FurniturePriors priors;
  for (RoomType room : api::AllRoomTypes()) {
    for (const CatalogEntry& e : Catalog()) {
      FurniturePrior p;
      p.asset = e.asset;
      p.category = e.category;
      p.placement = e.placement;
      p.max_count = e.max_count;
      p.on = e.on;
      p.size = e.size;
      std::vector<std::string> sources;
      std::vector<double> probs;
      // ProcTHOR rating (the TV is rated through what it stands on).
      if (*e.procthor) {
        for (const auto& [type, key] : kProcthorRooms) {
          if (type != room) continue;
          int rating = -1;
          if (std::string(e.asset) == "Television") {
            // ProcTHOR stands a television on each TV stand: rate it as the stand.
            const json& r = placement[key]["TVStand"];
            if (r.is_number()) {
              probs.push_back(RatingProbability(r.get<int>()));
              sources.push_back("procthor");
            }
          } else if (placement[key].contains(e.procthor) && placement[key][e.procthor].is_number()) {
            rating = placement[key][e.procthor].get<int>();
            probs.push_back(RatingProbability(rating));
            sources.push_back("procthor");
          }
        }
        // ProcTHOR's median asset size, width x depth x height (its y is up).
        if (assets.contains(e.procthor) && std::string(e.asset) != "CounterTop" &&
            std::string(e.asset) != "KitchenSink" && std::string(e.asset) != "ShowerCabin") {
          std::vector<double> xs, ys, zs;
          for (const auto& a : assets[e.procthor]) {
            xs.push_back(a["boundingBox"]["x"].get<double>());
            ys.push_back(a["boundingBox"]["y"].get<double>());
            zs.push_back(a["boundingBox"]["z"].get<double>());
          }
          auto median = [](std::vector<double> v) {
            std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
            return v[v.size() / 2];
          };
          if (!xs.empty()) p.size = Vec3(median(xs), median(zs), median(ys));
        }
        if (placement["multiplePerRoom"].contains(e.procthor) && placement["multiplePerRoom"][e.procthor].is_boolean() &&
            !placement["multiplePerRoom"][e.procthor].get<bool>()) {
          p.max_count = 1;
        }
      }
      // MP3D frequency, where this piece stands for its category in this room.
      const bool represents = e.mp3d_rooms.empty() ||
                              std::find(e.mp3d_rooms.begin(), e.mp3d_rooms.end(), room) != e.mp3d_rooms.end();
      if (represents && rooms_of_type[room] >= 5) {
        probs.push_back(static_cast<double>(holding[{room, e.mp3d_as.value_or(e.category)}]) / rooms_of_type[room]);
        sources.push_back("mp3d");
      }
      if (probs.empty()) continue;
      double mean = 0.0;
      for (double v : probs) mean += v;
      p.probability = std::round(1000.0 * mean / probs.size()) / 1000.0;
      if (p.probability < 0.02) continue;
      for (size_t i = 0; i < sources.size(); ++i) p.sources += (i ? "+" : "") + sources[i];
      p.size = (p.size * 1000.0).array().round() / 1000.0;
      priors.rooms[room].push_back(p);
    }
  }
  return priors;
}

std::string FurniturePriors::ToJson() const {
  json root = json::object();
  for (const auto& [room, list] : rooms) {
    json arr = json::array();
    for (const FurniturePrior& p : list) {
      arr.push_back({{"asset", p.asset},
                     {"category", std::string(api::ObjectCategoryName(p.category))},
                     {"probability", p.probability},
                     {"max_count", p.max_count},
                     {"placement", std::string(PlacementName(p.placement))},
                     {"size", {p.size.x(), p.size.y(), p.size.z()}},
                     {"on", p.on},
                     {"sources", p.sources}});
    }
    root[std::string(api::RoomTypeName(room))] = arr;
  }
  return root.dump(1) + "\n";
}

FurniturePriors FurniturePriors::FromJson(const std::string& text, const std::string& where) {
  FurniturePriors out;
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw FormatError(where + ": not valid JSON: " + e.what());
  }
  for (const auto& [key, list] : root.items()) {
    const auto room = api::RoomTypeFromName(key);
    if (!room) throw FormatError(where + ": " + key + ": unknown room type");
    for (size_t i = 0; i < list.size(); ++i) {
      const json& e = list[i];
      const std::string at = where + ": " + key + "[" + std::to_string(i) + "]";
      try {
        FurniturePrior p;
        p.asset = e.at("asset").get<std::string>();
        const auto c = api::ObjectCategoryFromName(e.at("category").get<std::string>());
        if (!c) throw FormatError(at + ".category: unknown object category");
        p.category = *c;
        p.probability = e.at("probability").get<double>();
        p.max_count = e.at("max_count").get<int>();
        const std::string pl = e.at("placement").get<std::string>();
        const auto placement = PlacementFromName(pl);
        if (!placement) throw FormatError(at + ".placement: unknown placement '" + pl + "'");
        p.placement = *placement;
        const json& s = e.at("size");
        p.size = Vec3(s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<double>());
        p.on = e.at("on").get<std::string>();
        p.sources = e.at("sources").get<std::string>();
        out.rooms[*room].push_back(p);
      } catch (const json::exception& ex) {
        throw FormatError(at + ": " + ex.what());
      }
    }
  }
  return out;
}

FurniturePriors FurniturePriors::Load(const std::string& path) { return FromJson(ReadFile(path), path); }

const FurniturePriors& FurniturePriors::Default() {
  static const FurniturePriors priors = Load(api::ShippedPath("scenes/furnish/priors.json"));
  return priors;
}

}  // namespace zsn::scenes
