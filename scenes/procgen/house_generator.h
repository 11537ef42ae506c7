// A seeded generator of single-floor houses in the spirit of ProcTHOR and
// Infinigen-Indoors: a room program (bedrooms, bathrooms, kitchen, living,
// dining, hallway, office, laundry, closet, entryway) laid out in two zones, a
// public one (living room along the private zone, kitchen, dining and entryway
// stacked beside it) and a private one (a hallway with rooms along both sides),
// then mirrored and rotated at random. The regularities an agent can exploit
// hold by construction and are checked by CheckHouseRules: the kitchen opens
// onto the dining room, each bedroom reaches a bathroom through hallways or
// directly, hallways join the private rooms to the public zone, one front door,
// every room reachable.
#pragma once

#include <cstdint>
#include <string>

#include "scenes/layout/layout.h"

namespace zsn::scenes {

struct HouseGeneratorConfig {
  int min_rooms = 4;
  int max_rooms = 15;
  double min_area = 60.0;   // m², floor inside the walls
  double max_area = 300.0;
  double interior_wall = 0.10;  // m
  double exterior_wall = 0.20;  // m
  double room_scale = 1.15;     // multiplies every room's sampled area (the tables are for modest homes)
  double wall_height = 2.6;
  double door_width = 0.9;
  double front_door_width = 1.0;
};

// The same seed and config give the same house, on every machine.
Layout GenerateHouse(uint64_t seed, const HouseGeneratorConfig& config = {},
                     const std::string& name = "");

struct HouseRules {
  bool kitchen_next_to_dining = true;    // a door or opening joins them (when both exist)
  bool bathroom_from_each_bedroom = true;
  bool hallways_join_zones = true;       // each hallway reaches a public room and >= 2 rooms
  bool one_exterior_door = true;
  bool every_room_reachable = true;      // through doors and on the robot's grid
  bool has_dining = false;               // whether the first rule applied
  bool has_hallway = false;              // whether the third rule applied
};

HouseRules CheckHouseRules(const Layout& layout, double robot_radius = 0.18);

}  // namespace zsn::scenes
