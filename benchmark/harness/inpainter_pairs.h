// The inpainter's training set taken from the EAM itself (docs/diffusion.md,
// "Trained on the agent's maps"): explorations of training houses (the
// eam-frontier policy with explore_only=1 and no inpainter, as in `eval eam`),
// and at each observed share of the navigable area in `shares` the EAM's input
// to the inpainter (agent/eam/inpainter_input.h) with the ground-truth plan
// rasterised on the same window. Validation and test sets are refused: the
// model is judged on them.
#pragma once

#include <string>
#include <vector>

#include "agent/diffusion/training/plan_pairs.h"
#include "agent/policies/policy.h"

namespace zsn::bench {

struct PairOptions {
  std::vector<std::string> datasets = {"procgen-train", "r2v-train"};
  int houses = 100;        // per data set
  int starts = 2;          // episodes (starts) per house
  // Start k of a house explores with classifiers[k % size]: the inputs carry
  // each classifier's kind of error.
  std::vector<std::string> classifiers = {"sbert", "naive-bayes"};
  std::vector<double> shares;  // default: 0.05, 0.10, ..., 0.95
  int min_known = 40;      // model cells known at least, else the map is skipped
  int max_steps = 400;
  int workers = 1;
  std::string cache_dir;
  agent::Params params;    // further eam-frontier parameters
  uint64_t seed = 0;
  bool progress = true;
};

struct PairReport {
  std::vector<agent::diffusion::ObservedPlan> pairs;  // in house, start, share order
  int explorations = 0, failures = 0, skipped = 0;
};

PairReport MakeInpainterPairs(const PairOptions& options);

}  // namespace zsn::bench
