// The paper's component validation of the EAM (its Table 2): exploration
// without a target (the eam-frontier policy with explore_only=1: explore until
// no frontier is left or the step budget is spent) in the first houses of each
// data set, once per (room classifier, diffusion on/off), with the room map
// scored against the ground truth (SUC, EPP; benchmark/metrics) at the end and
// every `score_every` steps. Every combination runs on the same houses from
// the same start (each house's first episode), so differences are paired.
#pragma once

#include <string>
#include <vector>

#include "agent/policies/policy.h"
#include "benchmark/metrics/metrics.h"

namespace zsn::bench {

struct EamEvalOptions {
  // Data set names, each optionally with its episode file: "procgen-val:long.jsonl.gz"
  // (default episodes.jsonl.gz). Never procgen-test: it is held back.
  std::vector<std::string> datasets = {"procgen-val:long.jsonl.gz", "r2v-val"};
  int houses = 10;            // per data set: the first N scenes of its episode file
  std::vector<std::string> classifiers = {"sbert", "sbert-base", "naive-bayes"};
  std::vector<int> diffusion = {1, 0};
  int max_steps = 400;
  int score_every = 25;
  int workers = 1;
  std::string cache_dir;      // default: $ZSN_CACHE or .cache/zsonbench
  agent::Params params;       // further eam-frontier parameters
  uint64_t seed = 0;
  bool progress = true;       // a line on stderr every 10 explorations
};

struct EamEvalEpisode {
  std::string dataset, episode_id, classifier;
  bool diffusion = false;
  int steps = 0;
  // At the end (NaN when undefined); EPP is also averaged over the scores
  // taken while exploring (`epp_exploring`, the paper's protocol: EPP is
  // recorded during exploration, SUC once the house is explored).
  double suc = 0.0, epp = 0.0, suc_no_living = 0.0, predicted_precision = 0.0;
  double epp_exploring = 0.0;
  double observed_share = 0.0;
  int predictions = 0;
  double eam_s = 0.0, agent_s = 0.0, predict_s = 0.0;
  std::string failure;
  std::vector<std::pair<int, double>> suc_curve, epp_curve;  // (step, value)
};

struct EamEvalRow {
  std::string classifier;
  bool diffusion = false;
  int n = 0;                     // episodes with a score
  MeanInterval suc, epp, suc_no_living;  // epp: of epp_exploring
  double predicted_precision = 0.0;  // mean over episodes with predictions
  double observed_share = 0.0;
  double predictions_per_episode = 0.0, predict_s_per_call = 0.0, eam_ms_per_step = 0.0, agent_ms_per_step = 0.0;
  double slowest_episode_s = 0.0;
  std::string slowest_episode;
  int failures = 0;
  std::vector<int> steps;        // the curve's steps: score_every, 2 * score_every, ...
  std::vector<double> suc_curve, epp_curve;  // means at those steps (an ended episode keeps its last score)
};

struct EamEvalReport {
  std::vector<EamEvalRow> rows;  // classifiers x diffusion, in the options' order
  std::vector<EamEvalEpisode> episodes;
};

EamEvalReport EvaluateEam(const EamEvalOptions& options);

}  // namespace zsn::bench
