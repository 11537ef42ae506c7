// The canonical room and object taxonomies, and the explicit maps into them from
// the label sets of the data sources: MP3D region labels (codes and names), R2V
// room labels, RPLAN room-type codes, ProcTHOR room types, and for objects
// MP3D mpcat40 / nyuClass names, ProcTHOR object types and R2V fixtures.
//
// Everything an agent may include: no scene data, just names and ids.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace zsn::api {

// The canonical room types (DESIGN.md: about 15). Values are stable ids used
// in files and grids; kCount is the number of types.
enum class RoomType : int {
  kBedroom = 0,
  kBathroom,
  kToilet,
  kKitchen,
  kLivingRoom,
  kDiningRoom,
  kHallway,
  kOffice,
  kCloset,
  kLaundry,
  kEntryway,
  kBalcony,
  kStairs,
  kGarage,
  kOther,
  kCount
};
inline constexpr int kNumRoomTypes = static_cast<int>(RoomType::kCount);

// "bedroom", "living_room", ...: the snake_case name used in files.
std::string_view RoomTypeName(RoomType type);
// Plain English for prompts and sentence encoders: "living room".
std::string_view RoomTypeText(RoomType type);
// Inverse of RoomTypeName (also accepts RoomTypeText and case/space variants).
std::optional<RoomType> RoomTypeFromName(std::string_view name);
std::vector<RoomType> AllRoomTypes();

// Source label maps. Each returns nullopt for a label the source has but that is
// no room (an R2V pipe shaft "PS", an MP3D "junk" region) or an unknown label.
std::optional<RoomType> RoomTypeFromMp3dCode(char code);          // 'a' = bathroom, ...
std::optional<RoomType> RoomTypeFromMp3dLabel(std::string_view);  // "family room", ...
std::optional<RoomType> RoomTypeFromR2vLabel(std::string_view);   // "restroom", ...
std::optional<RoomType> RoomTypeFromRplanCode(int code);          // 1 = living, ...
std::optional<RoomType> RoomTypeFromProcthor(std::string_view);   // "LivingRoom", ...

// The canonical object categories: the 21 MP3D ObjectNav targets first (so the
// HM3D 6 are among them), then further household categories.
enum class ObjectCategory : int {
  kChair = 0,
  kTable,
  kPicture,
  kCabinet,
  kCushion,
  kSofa,
  kBed,
  kChestOfDrawers,
  kPlant,
  kSink,
  kToilet,
  kStool,
  kTowel,
  kTvMonitor,
  kShower,
  kBathtub,
  kCounter,
  kFireplace,
  kGymEquipment,
  kSeating,
  kClothes,
  // Beyond the MP3D-21.
  kMirror,
  kLighting,
  kShelving,
  kCurtain,
  kRefrigerator,
  kStove,
  kWashingMachine,
  kAppliances,
  kFurniture,
  kGarbageCan,
  kCount
};
inline constexpr int kNumObjectCategories = static_cast<int>(ObjectCategory::kCount);

std::string_view ObjectCategoryName(ObjectCategory category);  // "tv_monitor"
std::string_view ObjectCategoryText(ObjectCategory category);  // "tv monitor"
std::optional<ObjectCategory> ObjectCategoryFromName(std::string_view name);
std::vector<ObjectCategory> AllObjectCategories();

// Named target subsets of the ObjectNav benchmarks.
const std::vector<ObjectCategory>& Hm3dTargets();   // chair bed plant toilet tv_monitor sofa
const std::vector<ObjectCategory>& Mp3dTargets();   // the 21 MP3D ObjectNav categories
// "hm3d-6", "mp3d-21" or "all"; nullopt for another name.
std::optional<std::vector<ObjectCategory>> TargetSet(std::string_view name);

// Object label maps.
std::optional<ObjectCategory> ObjectFromMpcat40(std::string_view name);   // "tv_monitor"
std::optional<ObjectCategory> ObjectFromProcthor(std::string_view type);  // "ArmChair"
std::optional<ObjectCategory> ObjectFromR2vFixture(std::string_view);     // "washing_basin"

// Lower case, spaces/hyphens/slashes to '_', runs of '_' collapsed, trimmed.
std::string NormalizeLabel(std::string_view label);

}  // namespace zsn::api
