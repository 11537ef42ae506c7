// The paper's protocol for the EAM's prediction at a fixed observed share
// (`zsonbench eval eam`): the agent's room map taken the first step the
// observed share of the navigable area reaches 20, 40, 60, 80%, with a
// prediction made then, scored beside two ceilings:
//   perfect   a predictor right on every unseen room cell of the house:
//             unseen room cells / seen room cells (EPP's largest value);
//   offline   the same inpainter given the ground-truth plan on the same seen
//             area (true types, walls, doors, outside): what the model reaches
//             when its input is right, the figure docs/diffusion.md measures
//             on exploration masks;
// and how the EAM's input to the inpainter compares with the truth: its walls
// (precision and recall against the plan's, one model cell of tolerance) and
// its room types on the seen cells.
#pragma once

#include <Eigen/Core>

#include "agent/diffusion/inpainter.h"
#include "agent/eam/inpainter_input.h"
#include "agent/api/room_type_map.h"
#include "agent/eam/room_classifier.h"
#include "benchmark/metrics/room_map_metrics.h"
#include "scenes/layout/layout.h"

namespace zsn::bench {

struct ShareScore {
  double share = 0.0, observed = 0.0;  // asked for, and the coverage's at that step
  int step = 0;
  double epp = 0.0, precision = 0.0;   // the agent's (precision NaN without predictions)
  double outside = 0.0;                // share of its predicted cells outside every room (NaN without predictions)
  double perfect = 0.0;                // the perfect predictor's EPP
  double offline_epp = 0.0, offline_precision = 0.0;  // NaN without an inpainter
  double wall_precision = 0.0, wall_recall = 0.0;     // of the inpainter's input (NaN without walls)
  double input_rooms_right = 0.0;      // model cells typed in the input whose type is the plan's
  double suc = 0.0;                    // the agent's SUC then
  // The SUC attribution (TrueRoomLists; not a ceiling: a room without an
  // object found counts as wrong): the agent's SUC were its regions the true
  // rooms, and the share of the observed room cells whose room holds none of
  // its object cells (NaN without an object classifier).
  double true_rooms_suc = 0.0, empty_rooms = 0.0;
};

// Unseen room cells / seen room cells on the map's cells (NaN when none is seen).
double PerfectEpp(const agent::RoomTypeMap& map, const RoomTruth& truth);

// The map with its unseen cells replaced by `inpainter`'s answer to the
// ground-truth plan (rasterised from `layout` on the EAM's window) observed on
// the model cells the map has mostly seen; unseen cells are predicted where the
// model gives a room at least `min_floor` and its type a confidence at least
// `min_prediction` (the EAM's own rules, eam_min_floor and eam_min_prediction).
agent::RoomTypeMap OfflinePrediction(const agent::RoomTypeMap& map, const Eigen::Vector2d& robot,
                                     const scenes::Layout& layout, const agent::diffusion::Inpainter& inpainter,
                                     double min_floor, bool window_on_robot = false, double min_prediction = 0.0);

// Everything above for one map (`inpainter` may be null: no offline figures).
ShareScore ScoreAtShare(const agent::RoomTypeMap& map, const Eigen::Vector2d& robot, const RoomTruth& truth,
                        const scenes::Layout& layout, const agent::diffusion::Inpainter* inpainter, double min_floor,
                        const agent::eam::WallRule& rule = {}, bool window_on_robot = false,
                        double min_prediction = 0.0);

// The room classifier's ceiling on a house: each room's whole object list
// (every instance the layout puts in it, each category once, in the EAM's
// description order) classified, against its type; the share of the floor area
// whose room is right (a room without objects counts as wrong).
struct ListCeiling {
  int rooms = 0, rooms_right = 0;
  double area = 0.0, area_right = 0.0;
};
ListCeiling ClassifyRoomLists(const scenes::Layout& layout, const agent::eam::RoomClassifier& classifier);

// What the room layer would reach if its regions were the true rooms: each
// room of `layout` takes `classifier`'s answer to the categories of the
// map's object cells inside it (RoomTypeMap::object: a category at least 50%
// likely), each category once, on its observed cells; a room without one has
// no type. Fills `true_rooms_suc` (right / observed room cells) and
// `empty_rooms` (observed room cells of rooms without an object cell); both
// NaN when no room cell is observed.
void TrueRoomLists(const agent::RoomTypeMap& map, const scenes::Layout& layout,
                   const agent::eam::RoomClassifier& classifier, ShareScore& score);

}  // namespace zsn::bench
