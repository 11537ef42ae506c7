// The paper's component validation of the EAM (its Table 2): exploration
// without a target (the eam-frontier policy with explore_only=1: explore until
// no frontier is left or the step budget is spent) in the first houses of each
// data set, once per (room classifier, diffusion on/off), with the room map
// scored against the ground truth (SUC, EPP; benchmark/metrics) at the end and
// every `score_every` steps. Every combination runs on the same houses from
// the same start (each house's first episode), so differences are paired.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "agent/policies/policy.h"
#include "benchmark/harness/eam_protocol.h"
#include "benchmark/metrics/metrics.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"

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
  // Observed shares of the navigable area at which the prediction is scored
  // (eam_protocol.h); empty: none.
  std::vector<double> shares = {0.2, 0.4, 0.6, 0.8};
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
  std::vector<ShareScore> at_share;  // the shares the exploration reached, in order
};

// One observed share's figures over the episodes that reached it.
struct EamShareRow {
  double share = 0.0;
  int n = 0;                       // episodes that reached the share
  MeanInterval epp;
  double precision = 0.0, outside = 0.0, perfect = 0.0, offline_epp = 0.0, offline_precision = 0.0;
  double wall_precision = 0.0, wall_recall = 0.0, input_rooms_right = 0.0;
  double suc = 0.0, true_rooms_suc = 0.0, empty_rooms = 0.0;  // means (ShareScore)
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
  std::vector<EamShareRow> shares;  // one per EamEvalOptions::shares
  // The classifier on each evaluated house's true rooms' whole object lists
  // (eam_protocol.h; NaN for a classifier of pixels): what SUC could reach
  // if every cell were described by all of its own room's objects and only those.
  double list_ceiling_rooms = 0.0, list_ceiling_area = 0.0;
};

struct EamEvalReport {
  std::vector<EamEvalRow> rows;  // classifiers x diffusion, in the options' order
  std::vector<EamEvalEpisode> episodes;
};

EamEvalReport EvaluateEam(const EamEvalOptions& options);

// The houses both the evaluation and the inpainter's training pairs explore:
// per data set ("name" or "name:episode file"), the first `houses` scenes of
// its episode file with up to `per_house` of each scene's episodes (their
// starts), in file order.
struct EvalHouse {
  std::string dataset, folder;
  sim::Episode episode;
};
std::vector<EvalHouse> FirstHouses(const std::vector<std::string>& datasets, int houses, int per_house,
                                   const std::string& cache_dir);

// Scenes loaded once and shared by the workers while any of them holds one.
class SceneCache {
 public:
  std::shared_ptr<const sim::SceneModel> Get(const std::string& path);

 private:
  std::mutex mutex_;
  std::map<std::string, std::weak_ptr<const sim::SceneModel>> scenes_;
};

}  // namespace zsn::bench
