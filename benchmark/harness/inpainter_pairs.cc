#include "benchmark/harness/inpainter_pairs.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "agent/diffusion/training/rasterize.h"
#include "agent/eam/inpainter_input.h"
#include "agent/policies/eam_policy.h"
#include "benchmark/harness/eam_eval.h"
#include "benchmark/harness/run_episode.h"
#include "core/error.h"

namespace zsn::bench {
namespace fs = std::filesystem;
namespace diffusion = agent::diffusion;

namespace {

// The pairs of one exploration's maps.
std::vector<diffusion::ObservedPlan> PairsOf(const EpisodeResult& r, const sim::SceneModel& scene, const std::string& name,
                                             int min_known, const agent::eam::WallRule& rule, int* skipped) {
  std::vector<diffusion::ObservedPlan> out;
  int last_step = -1;
  for (const RoomMapAtShare& a : r.telemetry.room_at_share) {
    if (a.step == last_step) continue;  // several shares reached at one step: one map
    last_step = a.step;
    const agent::eam::PlanWindow window = agent::eam::InpainterWindow(a.map, a.robot, diffusion::kGridSize, diffusion::kCellSize);
    diffusion::ObservedPlan p;
    p.observed = agent::eam::InpainterInput(a.map, window, rule);
    int known = 0;
    for (uint8_t c : p.observed.cells) known += c != diffusion::kUnknown;
    if (known < min_known) {
      ++*skipped;
      continue;
    }
    diffusion::RasterizeOptions ro;
    ro.center = window.center;
    p.plan = diffusion::Rasterize(scene.layout(), ro);
    char share[16];
    std::snprintf(share, sizeof share, "%.2f", a.share);
    p.plan.name = p.observed.name = name + "@" + share;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

PairReport MakeInpainterPairs(const PairOptions& o) {
  for (const std::string& d : o.datasets) {
    if (d.find("-val") != std::string::npos || d.find("-test") != std::string::npos) {
      throw Error("train eam-pairs: " + d + " is a validation or test set; the inpainter is trained on training houses only");
    }
  }
  if (o.classifiers.empty() || o.houses < 1 || o.starts < 1) throw Error("train eam-pairs: nothing to explore");
  std::vector<double> shares = o.shares;
  if (shares.empty()) {
    for (int k = 1; k <= 19; ++k) shares.push_back(0.05 * k);
  }
  const std::vector<EvalHouse> houses = FirstHouses(o.datasets, o.houses, o.starts, o.cache_dir);
  std::vector<std::vector<diffusion::ObservedPlan>> found(houses.size());
  std::vector<int> failed(houses.size(), 0), skipped(houses.size(), 0);
  std::map<std::string, int> start_of;  // the start's index within its house
  std::vector<int> start(houses.size());
  for (size_t i = 0; i < houses.size(); ++i) start[i] = start_of[houses[i].dataset + "/" + houses[i].episode.scene]++;
  const agent::eam::WallRule rule = agent::WallRuleFrom(o.params, agent::EamParams());
  SceneCache scenes;
  std::atomic<size_t> next{0}, done{0};
  auto work = [&] {
    for (size_t t = next++; t < houses.size(); t = next++) {
      const EvalHouse& h = houses[t];
      const auto scene = scenes.Get((fs::path(h.folder) / h.episode.scene).string());
      EpisodeSettings s;
      s.policy = "eam-frontier";
      s.params = o.params;
      s.params["explore_only"] = 1;
      s.params["diffusion"] = 0;
      s.params["room_classifier"] = o.classifiers[start[t] % o.classifiers.size()];
      s.seed = o.seed;
      s.max_steps = o.max_steps;
      s.room_score_shares = shares;
      const EpisodeResult r = RunEpisode(scene, h.episode, s);
      if (!r.failure.empty()) {
        failed[t] = 1;
      } else {
        found[t] = PairsOf(r, *scene, h.dataset + "/" + h.episode.id, o.min_known, rule, &skipped[t]);
      }
      const size_t n = ++done;
      if (o.progress && (n % 10 == 0 || n == houses.size())) std::fprintf(stderr, "train eam-pairs: %zu / %zu explorations\n", n, houses.size());
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, o.workers); ++w) threads.emplace_back(work);
  for (auto& th : threads) th.join();
  PairReport report;
  report.explorations = static_cast<int>(houses.size());
  for (size_t t = 0; t < houses.size(); ++t) {
    report.failures += failed[t];
    report.skipped += skipped[t];
    for (auto& p : found[t]) report.pairs.push_back(std::move(p));
  }
  return report;
}

}  // namespace zsn::bench
