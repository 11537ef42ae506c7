// Training the floor-plan diffusion model from scratch: batches of plans drawn
// with per-plan weights, each turned by one of the eight rotations/flips and
// shifted at random within its outside margin; a uniform noise level per plan;
// cross-entropy of the predicted clean classes; AdamW with linear warm-up and
// cosine decay; an exponential moving average of the weights is what is saved.
// Every random choice is seeded.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/diffusion/model.h"
#include "agent/diffusion/training/plan_pairs.h"

namespace zsn::agent::diffusion {

struct TrainOptions {
  int steps = 10000;
  int batch = 24;
  double lr = 1e-3;
  double warmup = 0.05;  // share of the steps
  double ema = 0.998;
  double clip = 1.0;
  uint64_t seed = 0;
  int log_every = 50;
  // Conditional models: the share of plans shown with an exploration mask (the
  // rest with nothing observed) and the observed share of the house drawn.
  double observed_share = 0.8;
  double min_observed = 0.1, max_observed = 0.7;
  double known_weight = 1.0;  // loss weight of observed cells (unobserved: 1)
  // Pairs of the agent's own maps (plan_pairs.h): the share of the draws that
  // are pairs, shown with the agent's observation instead of a mask of the
  // plan (turned by the same rotation/flip as their plan, not shifted: the
  // agent's window is placed as the agent places it).
  double pair_share = 0.0;
  // A model directory to start from (fine-tuning); empty: from scratch.
  std::string init;
};

struct LossPoint {
  int step = 0;
  double loss = 0.0;  // mean over the last log_every steps
  double seconds = 0.0;
};

using DiffusionLogger = std::function<void(const std::string& line)>;

struct TrainResult {
  std::unique_ptr<DiffusionModel> model;  // the moving average
  std::vector<LossPoint> curve;
};

// `weights` (one per plan, or empty for equal) sets how often each plan is drawn.
TrainResult TrainDiffusion(const std::vector<PlanGrid>& plans, const std::vector<double>& weights,
                           const ModelConfig& config, const TrainOptions& options, const DiffusionLogger& log,
                           const std::vector<ObservedPlan>& pairs = {});

// A plan moved by (dr, dc) cells, outside filling what comes in; the shift
// never pushes a non-outside cell off the grid (it is clamped to the margin).
PlanGrid ShiftWithinMargin(const PlanGrid& grid, int dr, int dc);

}  // namespace zsn::agent::diffusion
