// Small hand-made plans shared by the diffusion tests.
#pragma once

#include "agent/diffusion/training/rasterize.h"
#include "scenes/layout/layout.h"

namespace zsn::agent::diffusion::testing {

// Two rooms side by side, 4 m x 3 m each (bedroom west, kitchen east), 0.1 m
// walls on the centre lines x = 0, 4, 8 and y = 0, 3, a door 0.9 m wide in
// the middle wall from y = 1.0 to 1.9.
inline scenes::Layout TwoRooms(bool door = true) {
  scenes::Layout l;
  l.name = "two-rooms";
  const double h = 0.05;
  scenes::Room a;
  a.id = 0;
  a.type = api::RoomType::kBedroom;
  a.polygon = {{h, h}, {4 - h, h}, {4 - h, 3 - h}, {h, 3 - h}};
  scenes::Room b;
  b.id = 1;
  b.type = api::RoomType::kKitchen;
  b.polygon = {{4 + h, h}, {8 - h, h}, {8 - h, 3 - h}, {4 + h, 3 - h}};
  l.rooms = {a, b};
  auto wall = [&](scenes::Vec2 p, scenes::Vec2 q, bool exterior) {
    scenes::Wall w;
    w.id = static_cast<int>(l.walls.size());
    w.a = p;
    w.b = q;
    w.exterior = exterior;
    l.walls.push_back(w);
  };
  wall({0, 0}, {8, 0}, true);
  wall({8, 0}, {8, 3}, true);
  wall({8, 3}, {0, 3}, true);
  wall({0, 3}, {0, 0}, true);
  wall({4, 0}, {4, 3}, false);
  if (door) {
    scenes::Opening d;
    d.a = {4, 1.0};
    d.b = {4, 1.9};
    d.wall = 4;
    d.rooms = {0, 1};
    l.doors.push_back(d);
  }
  return l;
}

// Sets the rectangle [r0, r1) x [c0, c1) of a grid to class `c`.
inline void Paint(PlanGrid& g, int r0, int r1, int c0, int c1, uint8_t c) {
  for (int r = r0; r < r1; ++r) {
    for (int col = c0; col < c1; ++col) g.at(r, col) = c;
  }
}

}  // namespace zsn::agent::diffusion::testing
