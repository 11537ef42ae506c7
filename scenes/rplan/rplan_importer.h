// Importer for RPLAN floor plans in the House-GAN++ JSON form: `room_type` (one
// code per room or door: living 1, kitchen 2, bedroom 3, bathroom 4, balcony 5,
// entrance 6, dining 7, study 8, storage 10, front door 15, interior door 17),
// `boxes`, `edges` (each room's and door's outline as a closed chain, in the
// order of room_type) and `ed_rm`. Coordinates are pixels of a 256 x 256 image.
//
// Rooms are the outlines given; walls run along each room edge, centred half a
// wall outside it, as thick as the gap RPLAN leaves between rooms; doors are the
// door boxes' long axes, joining the rooms found on either side. The scale comes,
// as for R2V, from the median interior door (taken as 0.80 m). A door narrower
// than min_door_width (its pixels place it but hardly measure it) is widened
// about its middle as far as the rooms on both sides allow. Where two rooms'
// edges differ in length, their walls overlap; only the uncovered part of the
// second is added, and every wall a door passes through is cut (the mesh's rule).
#pragma once

#include <string>

#include "scenes/r2v/r2v_importer.h"

namespace zsn::scenes {

struct RplanOptions {
  double door_width = 0.80;   // metres assumed for the median interior door
  double min_door_width = 0.70;  // narrower doors are widened where the rooms allow
  double wall_height = 2.6;
};

ImportOutcome ImportRplan(const std::string& text, const std::string& name,
                          const std::string& where, const RplanOptions& options = {});
ImportOutcome ImportRplanFile(const std::string& path, const std::string& name,
                              const RplanOptions& options = {});

}  // namespace zsn::scenes
