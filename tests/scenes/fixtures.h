// Tiny inline houses for scenes tests.
#pragma once

#include <string>

#include "scenes/layout/layout_json.h"

namespace zsn::scenes::testing {

// Two rooms side by side, 4 m x 3 m each, joined by a 1 m door in the wall at
// x = 4 (y from 1 to 2), with an exterior door in the living room's south wall.
inline const char* kTwoRooms = R"({
 "format": "zsonbench-layout", "version": 1,
 "name": "two_rooms", "source": "test", "source_id": "inline", "wall_height": 2.5,
 "rooms": [
  {"id": 0, "type": "bedroom", "source_label": "bedroom",
   "polygon": [[0.05, 0.05], [3.95, 0.05], [3.95, 2.95], [0.05, 2.95]]},
  {"id": 1, "type": "living_room", "source_label": "living",
   "polygon": [[4.05, 0.05], [7.95, 0.05], [7.95, 2.95], [4.05, 2.95]]}
 ],
 "walls": [
  {"id": 0, "a": [0, 0], "b": [8, 0], "thickness": 0.1, "exterior": true},
  {"id": 1, "a": [8, 0], "b": [8, 3], "thickness": 0.1, "exterior": true},
  {"id": 2, "a": [8, 3], "b": [0, 3], "thickness": 0.1, "exterior": true},
  {"id": 3, "a": [0, 3], "b": [0, 0], "thickness": 0.1, "exterior": true},
  {"id": 4, "a": [4, 0], "b": [4, 3], "thickness": 0.1, "exterior": false}
 ],
 "doors": [
  {"id": 0, "a": [4, 1], "b": [4, 2], "wall": 4, "rooms": [0, 1], "exterior": false, "height": 2.1},
  {"id": 1, "a": [6, 0], "b": [7, 0], "wall": 0, "rooms": [1], "exterior": true, "height": 2.1}
 ],
 "windows": [
  {"id": 0, "a": [1, 3], "b": [2.5, 3], "wall": 2, "rooms": [0], "exterior": true, "height": 1.2, "sill": 0.9}
 ],
 "exterior_door": 1,
 "objects": [
  {"id": 1, "category": "bed", "asset": "Bed", "room": 0, "position": [1.1, 1.5, 0],
   "yaw": 0, "size": [2.0, 1.6, 0.6], "placement": "wall", "mesh": "box"}
 ]
})";

inline Layout TwoRooms() {
  return LayoutFromJson(nlohmann::json::parse(kTwoRooms), "two_rooms");
}

}  // namespace zsn::scenes::testing
