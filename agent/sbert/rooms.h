// Room samples: the objects seen in one room (or frame) and its room type, as
// in ../shared/data/mp3d-rooms/*.jsonl ({"room": "family room", "objects":
// ["sofa", "tv"]}); MP3D room labels map to the canonical room types through
// the taxonomy in sim/api (labels it does not know are counted and skipped).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/taxonomy.h"

namespace zsn::agent::sbert {

struct RoomSample {
  api::RoomType room = api::RoomType::kOther;
  std::string label;                 // the source's own label
  std::vector<std::string> objects;  // as given (duplicates kept)
};

struct RoomData {
  std::vector<RoomSample> samples;
  std::map<std::string, int> unmapped;  // label -> rooms skipped
};

// Errors name the file and line (not JSON, no "room" string, "objects" not a
// list of strings).
RoomData ReadRoomSamples(const std::string& jsonl_path);

// The scene description a sentence encoder reads: the objects, sorted and
// without duplicates, joined by ", " ("bed, chair, lamp"); "" for none.
std::string Describe(const std::vector<std::string>& objects);

}  // namespace zsn::agent::sbert
