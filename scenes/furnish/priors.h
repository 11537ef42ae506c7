// Furniture priors: for each canonical room type, which furniture appears in it
// with what probability, how it stands (against a wall, in a corner, in the
// middle, on a wall, on top of another piece) and how big it is.
//
// Computed from real annotations (ComputePriors, `zsonbench scenes priors`):
// ProcTHOR's placement ratings (never / sometimes / often, for kitchens, living
// rooms, bedrooms and bathrooms), placement flags and asset bounding boxes, and
// the object lists of the real MP3D rooms of the train split (how often a room
// of each type holds each category). Where both rate a piece for a room, the
// probability is their mean. The committed scenes/furnish/priors.json is the
// output; the furnisher reads only that file.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scenes/layout/layout.h"

namespace zsn::scenes {

struct FurniturePrior {
  std::string asset;            // "DiningTable"
  api::ObjectCategory category;
  double probability = 0.0;     // of at least one in a room of this type
  int max_count = 1;
  Placement placement = Placement::kWall;
  Vec3 size = Vec3::Ones();     // width, depth, height in metres
  std::string on;               // for kOnTop: the asset it stands on
  std::string sources;          // "procthor+mp3d", "mp3d", ...
};

struct FurniturePriors {
  std::map<api::RoomType, std::vector<FurniturePrior>> rooms;
  std::string ToJson() const;
  static FurniturePriors FromJson(const std::string& text, const std::string& where);
  static FurniturePriors Load(const std::string& path);
  // The committed file, next to this module's sources.
  static const FurniturePriors& Default();
};

// From ../shared/data: procthor/{placement-annotations,asset-database,receptacles}.json
// and mp3d-rooms/mp3d_rooms_mpcat40_train.jsonl.
FurniturePriors ComputePriors(const std::string& data_dir);

}  // namespace zsn::scenes
