// What every floor-plan inpainter gives: a room-type distribution for every
// cell of a partly observed plan, with a confidence, ready to be fused into the
// agent's map. The diffusion model and the simple fills it is judged against
// share this interface, so a stronger model drops in behind it.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "agent/diffusion/plan_grid.h"

namespace zsn::agent::diffusion {

struct RoomPrediction {
  int size = 0;
  std::vector<float> prob;        // size * size * kNumRooms, row-major cells, each row sums to 1
  std::vector<float> confidence;  // per cell in [0, 1]; 1 on observed room cells
  // Per cell, the probability that it is a room at all (not wall, door or
  // outside); empty from inpainters that only fill room types.
  std::vector<float> floor;
  // The model's own answer on every cell, the observed ones included
  // (size * size * kNumRooms, each row sums to 1 or is all zero, and its
  // probability of a room per cell): a model trained against the true plan
  // on noisy observations (the EAM's maps) gives here its estimate of an
  // observed cell's true type. Empty from inpainters that only fill, and when
  // no cell was unknown (no model call).
  std::vector<float> model, model_floor;
  const float* at(int cell) const { return prob.data() + static_cast<size_t>(cell) * kNumRooms; }
  float* at(int cell) { return prob.data() + static_cast<size_t>(cell) * kNumRooms; }
  int Argmax(int cell) const;
};

class Inpainter {
 public:
  virtual ~Inpainter() = default;
  virtual std::string name() const = 0;
  // `observed` holds classes where seen and kUnknown elsewhere. Observed room
  // cells keep their type (probability 1). Nothing observed: the prior; nothing
  // unknown: the observation itself. A grid of another size than the
  // inpainter's throws FormatError.
  virtual RoomPrediction Inpaint(const PlanGrid& observed) const = 0;
};

// Figures counted on train plans: room-type area shares and how often a room of
// type b is next to (shares a wall or door with) a room of type a.
struct PlanPriors {
  std::array<double, kNumRooms> area{};                           // shares, sum 1
  std::array<std::array<double, kNumRooms>, kNumRooms> adjacent{};  // row a: P(b next to a), rows sum to 1
  int plans = 0;
};
PlanPriors CountPriors(const std::vector<PlanGrid>& train);

// Nearest observed room: each unknown cell takes the type of the nearest
// observed room cell (Euclidean).
std::unique_ptr<Inpainter> MakeNearestRoomFill(int size = kGridSize);
// Majority: every unknown cell takes the type covering most of the observed
// floor (the prior's majority when no floor is observed).
std::unique_ptr<Inpainter> MakeMajorityFill(const PlanPriors& priors, int size = kGridSize);
// Room-adjacency prior: unknown cells within `continue_m` of an observed room
// continue it; farther cells take P(b next to a) for the nearest observed room a.
std::unique_ptr<Inpainter> MakeAdjacencyFill(const PlanPriors& priors, int size = kGridSize, double continue_m = 1.0);

// Shared by the inpainters: a prediction with every cell set to `fill` and the
// observed room cells one-hot.
RoomPrediction StartPrediction(const PlanGrid& observed, const std::array<double, kNumRooms>& fill);

}  // namespace zsn::agent::diffusion
