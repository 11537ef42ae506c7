#include "core/taxonomy.h"

#include <array>
#include <cctype>
#include <utility>

namespace zsn::api {
namespace {

struct RoomInfo {
  RoomType type;
  const char* name;
  const char* text;
};

constexpr std::array<RoomInfo, kNumRoomTypes> kRooms = {{
    {RoomType::kBedroom, "bedroom", "bedroom"},
    {RoomType::kBathroom, "bathroom", "bathroom"},
    {RoomType::kToilet, "toilet", "toilet"},
    {RoomType::kKitchen, "kitchen", "kitchen"},
    {RoomType::kLivingRoom, "living_room", "living room"},
    {RoomType::kDiningRoom, "dining_room", "dining room"},
    {RoomType::kHallway, "hallway", "hallway"},
    {RoomType::kOffice, "office", "office"},
    {RoomType::kCloset, "closet", "closet"},
    {RoomType::kLaundry, "laundry", "laundry room"},
    {RoomType::kEntryway, "entryway", "entryway"},
    {RoomType::kBalcony, "balcony", "balcony"},
    {RoomType::kStairs, "stairs", "stairs"},
    {RoomType::kGarage, "garage", "garage"},
    {RoomType::kOther, "other", "other room"},
}};

struct ObjectInfo {
  ObjectCategory category;
  const char* name;
  const char* text;
};

constexpr std::array<ObjectInfo, kNumObjectCategories> kObjects = {{
    {ObjectCategory::kChair, "chair", "chair"},
    {ObjectCategory::kTable, "table", "table"},
    {ObjectCategory::kPicture, "picture", "picture"},
    {ObjectCategory::kCabinet, "cabinet", "cabinet"},
    {ObjectCategory::kCushion, "cushion", "cushion"},
    {ObjectCategory::kSofa, "sofa", "sofa"},
    {ObjectCategory::kBed, "bed", "bed"},
    {ObjectCategory::kChestOfDrawers, "chest_of_drawers", "chest of drawers"},
    {ObjectCategory::kPlant, "plant", "plant"},
    {ObjectCategory::kSink, "sink", "sink"},
    {ObjectCategory::kToilet, "toilet", "toilet"},
    {ObjectCategory::kStool, "stool", "stool"},
    {ObjectCategory::kTowel, "towel", "towel"},
    {ObjectCategory::kTvMonitor, "tv_monitor", "tv monitor"},
    {ObjectCategory::kShower, "shower", "shower"},
    {ObjectCategory::kBathtub, "bathtub", "bathtub"},
    {ObjectCategory::kCounter, "counter", "counter"},
    {ObjectCategory::kFireplace, "fireplace", "fireplace"},
    {ObjectCategory::kGymEquipment, "gym_equipment", "gym equipment"},
    {ObjectCategory::kSeating, "seating", "seating"},
    {ObjectCategory::kClothes, "clothes", "clothes"},
    {ObjectCategory::kMirror, "mirror", "mirror"},
    {ObjectCategory::kLighting, "lighting", "lamp"},
    {ObjectCategory::kShelving, "shelving", "shelves"},
    {ObjectCategory::kCurtain, "curtain", "curtain"},
    {ObjectCategory::kRefrigerator, "refrigerator", "refrigerator"},
    {ObjectCategory::kStove, "stove", "stove"},
    {ObjectCategory::kWashingMachine, "washing_machine", "washing machine"},
    {ObjectCategory::kAppliances, "appliances", "appliance"},
    {ObjectCategory::kFurniture, "furniture", "furniture"},
    {ObjectCategory::kGarbageCan, "garbage_can", "garbage can"},
}};

template <typename T, size_t N>
std::optional<T> Lookup(const std::pair<const char*, T> (&table)[N], std::string_view key) {
  const std::string norm = NormalizeLabel(key);
  for (const auto& [name, value] : table) {
    if (norm == name) return value;
  }
  return std::nullopt;
}

using R = RoomType;
using O = ObjectCategory;

// MP3D region label names as written in the region annotations and in the
// llm_scene_understanding room files (normalised).
const std::pair<const char*, RoomType> kMp3dLabels[] = {
    {"bathroom", R::kBathroom},      {"bedroom", R::kBedroom},
    {"closet", R::kCloset},          {"dining_room", R::kDiningRoom},
    {"dining_booth", R::kDiningRoom}, {"entryway", R::kEntryway},
    {"foyer", R::kEntryway},         {"lobby", R::kEntryway},
    {"entryway_foyer_lobby", R::kEntryway}, {"familyroom", R::kLivingRoom},
    {"family_room", R::kLivingRoom}, {"garage", R::kGarage},
    {"hallway", R::kHallway},        {"library", R::kOffice},
    {"laundry_room", R::kLaundry},   {"laundryroom", R::kLaundry},
    {"mudroom", R::kLaundry},        {"laundryroom_mudroom", R::kLaundry},
    {"kitchen", R::kKitchen},        {"living_room", R::kLivingRoom},
    {"meeting_room", R::kOther},     {"conference_room", R::kOther},
    {"meetingroom_conferenceroom", R::kOther}, {"lounge", R::kLivingRoom},
    {"office", R::kOffice},          {"porch", R::kBalcony},
    {"terrace", R::kBalcony},        {"deck", R::kBalcony},
    {"porch_terrace_deck", R::kBalcony}, {"rec", R::kOther},
    {"game_room", R::kOther},        {"rec_game", R::kOther},
    {"stairs", R::kStairs},          {"staircase", R::kStairs},
    {"toilet", R::kToilet},          {"utility_room", R::kLaundry},
    {"utilityroom", R::kLaundry},    {"toolroom", R::kLaundry},
    {"tv", R::kLivingRoom},          {"television_room", R::kLivingRoom},
    {"workout", R::kOther},          {"gym", R::kOther},
    {"exercise", R::kOther},         {"outdoor", R::kOther},
    {"balcony", R::kBalcony},        {"other_room", R::kOther},
    {"bar", R::kOther},              {"classroom", R::kOther},
    {"spa", R::kBathroom},           {"sauna", R::kBathroom},
};

// R2V (LIFULL HOME'S) room labels. "washing_room" is the Japanese senmenjo:
// basin and washing machine, so laundry. "PS" (pipe shaft) is no room.
const std::pair<const char*, RoomType> kR2vLabels[] = {
    {"bedroom", R::kBedroom},        {"kitchen", R::kKitchen},
    {"bathroom", R::kBathroom},      {"restroom", R::kToilet},
    {"washing_room", R::kLaundry},   {"living_room", R::kLivingRoom},
    {"closet", R::kCloset},          {"balcony", R::kBalcony},
    {"corridor", R::kHallway},       {"entrance", R::kEntryway},
    {"stairs", R::kStairs},          {"dining_room", R::kDiningRoom},
};

const std::pair<const char*, RoomType> kProcthorRooms[] = {
    {"kitchen", R::kKitchen},
    {"livingroom", R::kLivingRoom},
    {"living_room", R::kLivingRoom},
    {"bedroom", R::kBedroom},
    {"bathroom", R::kBathroom},
};

const std::pair<const char*, ObjectCategory> kMpcat40[] = {
    {"chair", O::kChair},           {"table", O::kTable},
    {"picture", O::kPicture},       {"cabinet", O::kCabinet},
    {"cushion", O::kCushion},       {"sofa", O::kSofa},
    {"bed", O::kBed},               {"chest_of_drawers", O::kChestOfDrawers},
    {"plant", O::kPlant},           {"sink", O::kSink},
    {"toilet", O::kToilet},         {"stool", O::kStool},
    {"towel", O::kTowel},           {"mirror", O::kMirror},
    {"tv_monitor", O::kTvMonitor},  {"shower", O::kShower},
    {"bathtub", O::kBathtub},       {"counter", O::kCounter},
    {"fireplace", O::kFireplace},   {"lighting", O::kLighting},
    {"shelving", O::kShelving},     {"curtain", O::kCurtain},
    {"gym_equipment", O::kGymEquipment}, {"seating", O::kSeating},
    {"furniture", O::kFurniture},   {"appliances", O::kAppliances},
    {"clothes", O::kClothes},
    // Spellings of the llm_scene_understanding room files.
    {"tv", O::kTvMonitor},          {"appliance", O::kAppliances},
};

// ProcTHOR object types (normalised) that are furniture-sized and placed on the
// floor or a wall; small pickupable objects are not mapped.
const std::pair<const char*, ObjectCategory> kProcthorObjects[] = {
    {"armchair", O::kChair},          {"chair", O::kChair},
    {"bed", O::kBed},                 {"coffeetable", O::kTable},
    {"countertop", O::kCounter},      {"desk", O::kTable},
    {"diningtable", O::kTable},       {"sidetable", O::kTable},
    {"dresser", O::kChestOfDrawers},  {"floorlamp", O::kLighting},
    {"fridge", O::kRefrigerator},     {"garbagecan", O::kGarbageCan},
    {"houseplant", O::kPlant},        {"painting", O::kPicture},
    {"shelvingunit", O::kShelving},   {"sofa", O::kSofa},
    {"stool", O::kStool},             {"ottoman", O::kStool},
    {"footstool", O::kStool},         {"tvstand", O::kCabinet},
    {"television", O::kTvMonitor},    {"toilet", O::kToilet},
    {"sink", O::kSink},               {"washingmachine", O::kWashingMachine},
    {"clothesdryer", O::kAppliances}, {"bathtub", O::kBathtub},
    {"showerhead", O::kShower},       {"showercurtain", O::kCurtain},
    {"towel", O::kTowel},             {"pillow", O::kCushion},
    {"laundryhamper", O::kClothes},   {"dogbed", O::kFurniture},
    {"safe", O::kFurniture},          {"mirror", O::kMirror},
    {"stoveburner", O::kStove},       {"stove", O::kStove},
    {"microwave", O::kAppliances},    {"toaster", O::kAppliances},
    {"coffeemachine", O::kAppliances}, {"vacuumcleaner", O::kAppliances},
};

const std::pair<const char*, ObjectCategory> kR2vFixtures[] = {
    {"toilet", O::kToilet},
    {"bathtub", O::kBathtub},
    {"washing_basin", O::kSink},
    {"cooking_counter", O::kCounter},
};

}  // namespace

std::string NormalizeLabel(std::string_view label) {
  std::string out;
  out.reserve(label.size());
  for (char c : label) {
    char d = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (d == ' ' || d == '-' || d == '/' || d == '_' || d == '\t') d = '_';
    if (d == '_' && (out.empty() || out.back() == '_')) continue;
    out.push_back(d);
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

std::string_view RoomTypeName(RoomType type) {
  const int i = static_cast<int>(type);
  return (i >= 0 && i < kNumRoomTypes) ? kRooms[i].name : "invalid";
}

std::string_view RoomTypeText(RoomType type) {
  const int i = static_cast<int>(type);
  return (i >= 0 && i < kNumRoomTypes) ? kRooms[i].text : "invalid";
}

std::optional<RoomType> RoomTypeFromName(std::string_view name) {
  const std::string norm = NormalizeLabel(name);
  for (const auto& info : kRooms) {
    if (norm == info.name || norm == NormalizeLabel(info.text)) return info.type;
  }
  return std::nullopt;
}

std::vector<RoomType> AllRoomTypes() {
  std::vector<RoomType> out;
  for (const auto& info : kRooms) out.push_back(info.type);
  return out;
}

std::optional<RoomType> RoomTypeFromMp3dCode(char code) {
  switch (code) {
    case 'a': return R::kBathroom;
    case 'b': return R::kBedroom;
    case 'c': return R::kCloset;
    case 'd': return R::kDiningRoom;
    case 'e': return R::kEntryway;
    case 'f': return R::kLivingRoom;
    case 'g': return R::kGarage;
    case 'h': return R::kHallway;
    case 'i': return R::kOffice;
    case 'j': return R::kLaundry;
    case 'k': return R::kKitchen;
    case 'l': return R::kLivingRoom;
    case 'm': return R::kOther;
    case 'n': return R::kLivingRoom;
    case 'o': return R::kOffice;
    case 'p': return R::kBalcony;
    case 'r': return R::kOther;
    case 's': return R::kStairs;
    case 't': return R::kToilet;
    case 'u': return R::kLaundry;
    case 'v': return R::kLivingRoom;
    case 'w': return R::kOther;
    case 'x': return R::kOther;
    case 'y': return R::kBalcony;
    case 'z': return R::kOther;
    case 'B': return R::kOther;
    case 'C': return R::kOther;
    case 'D': return R::kDiningRoom;
    case 'S': return R::kBathroom;
    default: return std::nullopt;  // 'Z' junk, '-' no label
  }
}

std::optional<RoomType> RoomTypeFromMp3dLabel(std::string_view label) {
  return Lookup(kMp3dLabels, label);
}

std::optional<RoomType> RoomTypeFromR2vLabel(std::string_view label) {
  return Lookup(kR2vLabels, label);
}

std::optional<RoomType> RoomTypeFromRplanCode(int code) {
  switch (code) {
    case 1: return R::kLivingRoom;
    case 2: return R::kKitchen;
    case 3: return R::kBedroom;
    case 4: return R::kBathroom;
    case 5: return R::kBalcony;
    case 6: return R::kEntryway;
    case 7: return R::kDiningRoom;
    case 8: return R::kOffice;
    case 10: return R::kCloset;
    default: return std::nullopt;  // 15 front door, 17 interior door, unknown
  }
}

std::optional<RoomType> RoomTypeFromProcthor(std::string_view type) {
  return Lookup(kProcthorRooms, type);
}

std::string_view ObjectCategoryName(ObjectCategory category) {
  const int i = static_cast<int>(category);
  return (i >= 0 && i < kNumObjectCategories) ? kObjects[i].name : "invalid";
}

std::string_view ObjectCategoryText(ObjectCategory category) {
  const int i = static_cast<int>(category);
  return (i >= 0 && i < kNumObjectCategories) ? kObjects[i].text : "invalid";
}

std::optional<ObjectCategory> ObjectCategoryFromName(std::string_view name) {
  const std::string norm = NormalizeLabel(name);
  for (const auto& info : kObjects) {
    if (norm == info.name) return info.category;
  }
  return std::nullopt;
}

std::vector<ObjectCategory> AllObjectCategories() {
  std::vector<ObjectCategory> out;
  for (const auto& info : kObjects) out.push_back(info.category);
  return out;
}

const std::vector<ObjectCategory>& Hm3dTargets() {
  static const std::vector<ObjectCategory> targets = {O::kChair, O::kBed, O::kPlant,
                                                      O::kToilet, O::kTvMonitor, O::kSofa};
  return targets;
}

const std::vector<ObjectCategory>& Mp3dTargets() {
  static const std::vector<ObjectCategory> targets = [] {
    std::vector<ObjectCategory> t;
    for (int i = 0; i <= static_cast<int>(O::kClothes); ++i) t.push_back(static_cast<O>(i));
    return t;
  }();
  return targets;
}

std::optional<std::vector<ObjectCategory>> TargetSet(std::string_view name) {
  const std::string norm = NormalizeLabel(name);
  if (norm == "hm3d_6" || norm == "hm3d") return Hm3dTargets();
  if (norm == "mp3d_21" || norm == "mp3d") return Mp3dTargets();
  if (norm == "all") return AllObjectCategories();
  return std::nullopt;
}

std::optional<ObjectCategory> ObjectFromMpcat40(std::string_view name) {
  return Lookup(kMpcat40, name);
}

std::optional<ObjectCategory> ObjectFromProcthor(std::string_view type) {
  return Lookup(kProcthorObjects, type);
}

std::optional<ObjectCategory> ObjectFromR2vFixture(std::string_view fixture) {
  return Lookup(kR2vFixtures, fixture);
}

}  // namespace zsn::api
