// Importer for the Raster-to-Vector (Liu et al., ICCV 2017) floor-plan
// annotations of real Japanese apartments (LIFULL HOME'S): one element a line,
// `x1 y1 x2 y2 category d1 d2` in image pixels. Walls and doors are segments,
// fixtures (toilet, bathtub, washing_basin, cooking_counter) are boxes, and a
// room label is a small box somewhere inside its room.
//
// Method (docs/r2v-import.md):
//  - scale: image resolutions differ per plan, so each plan gets its own: the
//    median of one estimate per door (taken as door_width) and per fixture
//    (toilet, bathtub, basin, counter at their typical size relative to doors);
//  - the walls are drawn as a raster of kWallThickness at kCell, and rooms are
//    recovered by flood-filling it from each label box; a region holding several
//    labels (an open living-dining-kitchen) is split between them by geodesic
//    distance, and an opening joins the parts; large unlabelled enclosed regions
//    become rooms of type other, small ones (wall cavities, "PS" pipe shafts) solid;
//  - doors join the rooms found on either side; one leading outside is exterior.
#pragma once

#include <string>
#include <vector>

#include "scenes/layout/layout.h"

namespace zsn::scenes {

struct R2vOptions {
  double door_width = 0.80;      // metres assumed for the median door segment
  double min_door_width = 0.70;  // narrower doors are widened where the rooms allow
  double wall_thickness = 0.12;  // metres
  double cell = 0.05;            // flood-fill raster cell, metres
  double min_unlabeled_room = 1.5;  // m²: smaller unlabelled regions are solid
  double min_house_area = 8.0;   // m²: a smaller house means a wrong scale or a fragment
  double wall_height = 2.5;
};

struct R2vElement {
  double x1, y1, x2, y2;
  std::string category;
  int line;
};

// Parses the text; a malformed line is a FormatError naming `where` and the line.
std::vector<R2vElement> ParseR2v(const std::string& text, const std::string& where);

struct ImportOutcome {
  bool ok = false;
  std::string reason;  // why it was rejected ("open walls around kitchen", ...)
  Layout layout;       // filled when ok (and, for unreachable rooms, when rejected)
  double scale = 0.0;  // metres per pixel used
  int added_doors = 0;    // doors given to rooms that had none
  int dropped_rooms = 0;  // rooms of other floors of a multi-storey plan
};

// Imports one plan. Throws FormatError for a file that does not parse; returns a
// rejected outcome (with the reason) for a plan that parses but makes no house
// whose rooms are all reachable through doors.
ImportOutcome ImportR2v(const std::string& text, const std::string& name,
                        const std::string& where, const R2vOptions& options = {});
ImportOutcome ImportR2vFile(const std::string& path, const std::string& name,
                            const R2vOptions& options = {});

}  // namespace zsn::scenes
