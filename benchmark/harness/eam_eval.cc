#include "benchmark/harness/eam_eval.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "agent/diffusion/model.h"
#include "agent/eam/room_classifiers.h"
#include "agent/policies/eam_policy.h"
#include "benchmark/harness/run_episode.h"
#include "scenes/dataset/recipe.h"
#include "core/error.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"

namespace zsn::bench {
namespace fs = std::filesystem;

namespace {

struct Task {
  size_t house;  // index into houses
  size_t combo;  // index into combos
};

double Mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.0;
  for (double x : v) s += x;
  return s / v.size();
}

// The inpainter the policy would build from these parameters, for the offline
// ceiling (the same model, steps and samples).
std::shared_ptr<const agent::diffusion::Inpainter> OfflineInpainter(const agent::Params& params) {
  const std::vector<agent::ParamSpec>& specs = agent::EamParams();
  agent::diffusion::SamplerOptions o;
  o.steps = static_cast<int>(agent::Param(params, specs, "diffusion_steps"));
  o.samples = static_cast<int>(agent::Param(params, specs, "diffusion_samples"));
  o.replace_known = agent::Param(params, specs, "diffusion_repaint") != 0.0;
  return agent::diffusion::MakeDiffusionInpainter(
      agent::diffusion::DiffusionModel::Load(agent::TextParam(params, specs, "diffusion_model")), o);
}

// The classifier on the true rooms' object lists of the evaluated houses.
// `lists`: the run's classifiers of object lists by name (ShareScoring::lists);
// a classifier of pixels has none.
void ListCeilingOf(EamEvalRow& row, const std::vector<EvalHouse>& houses, SceneCache& scenes,
                   const std::map<std::string, std::shared_ptr<const agent::eam::RoomClassifier>>& lists) {
  row.list_ceiling_rooms = row.list_ceiling_area = std::nan("");
  const auto found = lists.find(row.classifier);
  if (found == lists.end()) return;
  const agent::eam::RoomClassifier* c = found->second.get();
  ListCeiling total;
  for (const EvalHouse& h : houses) {
    const ListCeiling l = ClassifyRoomLists(scenes.Get((fs::path(h.folder) / h.episode.scene).string())->layout(), *c);
    total.rooms += l.rooms, total.rooms_right += l.rooms_right, total.area += l.area, total.area_right += l.area_right;
  }
  if (total.rooms > 0) row.list_ceiling_rooms = static_cast<double>(total.rooms_right) / total.rooms;
  if (total.area > 0) row.list_ceiling_area = total.area_right / total.area;
}

// Means over the episodes that reached each share.
std::vector<EamShareRow> ShareRows(const std::vector<const EamEvalEpisode*>& episodes, const std::vector<double>& shares,
                                   uint64_t seed) {
  std::vector<EamShareRow> rows;
  for (size_t k = 0; k < shares.size(); ++k) {
    EamShareRow row;
    row.share = shares[k];
    std::vector<double> epp, prec, out, perfect, off, offp, wp, wr, ir, suc, tr, er;
    auto add = [](std::vector<double>& v, double x) {
      if (std::isfinite(x)) v.push_back(x);
    };
    for (const EamEvalEpisode* e : episodes) {
      if (k >= e->at_share.size()) continue;
      const ShareScore& a = e->at_share[k];
      ++row.n;
      add(epp, a.epp), add(prec, a.precision), add(out, a.outside), add(perfect, a.perfect), add(off, a.offline_epp);
      add(offp, a.offline_precision), add(wp, a.wall_precision), add(wr, a.wall_recall), add(ir, a.input_rooms_right);
      add(suc, a.suc), add(tr, a.true_rooms_suc), add(er, a.empty_rooms);
    }
    row.epp = BootstrapMean(epp, seed + 20 + k);
    row.precision = Mean(prec), row.outside = Mean(out), row.perfect = Mean(perfect), row.offline_epp = Mean(off);
    row.offline_precision = Mean(offp), row.wall_precision = Mean(wp), row.wall_recall = Mean(wr);
    row.input_rooms_right = Mean(ir);
    row.suc = Mean(suc), row.true_rooms_suc = Mean(tr), row.empty_rooms = Mean(er);
    rows.push_back(row);
  }
  return rows;
}

// How the room maps at the observed shares are scored: the inpainter of the
// offline ceiling (null without shares or diffusion) and the policy's rules.
struct ShareScoring {
  std::shared_ptr<const agent::diffusion::Inpainter> offline;
  double min_floor = 0.0, min_prediction = 0.0;  // eam_min_floor, eam_min_prediction
  agent::eam::WallRule wall_rule;
  bool window_on_robot = false;  // the EAM's window (eam_window_on_robot)
  // Per room classifier that reads object lists: it, for TrueRoomLists and
  // the classifier's ceiling (ListCeilingOf), loaded once.
  std::map<std::string, std::shared_ptr<const agent::eam::RoomClassifier>> lists;
};

// One exploration (eam-frontier, explore only) of house `h` with the room
// classifier and diffusion given, scored into `e`.
void Explore(const EamEvalOptions& o, const EvalHouse& h, const std::string& classifier, int diffusion,
             SceneCache& scenes, const ShareScoring& scoring, std::mutex& log_mutex, EamEvalEpisode& e) {
  const std::shared_ptr<const sim::SceneModel> scene = scenes.Get((fs::path(h.folder) / h.episode.scene).string());
  EpisodeSettings s;
  s.policy = "eam-frontier";
  s.params = o.params;
  s.params["explore_only"] = 1;
  s.params["room_classifier"] = classifier;
  s.params["diffusion"] = diffusion;
  s.seed = o.seed;
  s.max_steps = o.max_steps;
  s.room_score_every = o.score_every;
  s.room_score_shares = o.shares;
  const EpisodeResult r = RunEpisode(scene, h.episode, s);
  e.dataset = h.dataset;
  e.episode_id = h.episode.id;
  e.classifier = classifier;
  e.diffusion = diffusion != 0;
  e.steps = r.outcome.steps;
  e.failure = r.failure;
  e.suc = r.telemetry.room.suc;
  e.epp = r.telemetry.room.epp;
  e.suc_no_living = r.telemetry.room.suc_no_living;
  e.predicted_precision = r.telemetry.room.predicted_precision;
  if (!r.telemetry.has_room_map) e.suc = e.epp = e.suc_no_living = e.predicted_precision = std::nan("");
  e.observed_share = r.telemetry.observed_share;
  if (std::getenv("ZSN_EAM_DEBUG") && r.telemetry.has_room_map) {
    std::lock_guard<std::mutex> lock(log_mutex);
    for (int g = 0; g < api::kNumRoomTypes; ++g) {
      int n = 0;
      for (int v : r.telemetry.confusion[g]) n += v;
      if (n == 0) continue;
      std::fprintf(stderr, "  %-12s", std::string(api::RoomTypeName(static_cast<api::RoomType>(g))).c_str());
      for (int v : r.telemetry.confusion[g]) std::fprintf(stderr, " %4d", v);
      std::fprintf(stderr, "\n");
    }
    std::fprintf(stderr, "%s %s: observed %d correct %d untyped %d\n", e.episode_id.c_str(), classifier.c_str(),
                 r.telemetry.room.observed, r.telemetry.room.observed_correct, r.telemetry.room.observed_untyped);
  }
  e.predictions = r.telemetry.policy.eam_predictions;
  e.predict_s = r.telemetry.policy.eam_predict_seconds;
  e.eam_s = r.parts.eam;
  e.agent_s = r.agent_s;
  std::vector<double> exploring;
  for (const RoomScoreAt& a : r.telemetry.room_curve) {
    e.suc_curve.emplace_back(a.step, a.score.suc);
    e.epp_curve.emplace_back(a.step, a.score.epp);
    if (std::isfinite(a.score.epp)) exploring.push_back(a.score.epp);
  }
  if (exploring.empty() && std::isfinite(e.epp)) exploring.push_back(e.epp);
  e.epp_exploring = Mean(exploring);
  if (r.failure.empty()) {
    const sim::NavGrid& nav = scene->nav();
    const RoomTruth truth{nav.room_type(), Eigen::Vector2d(nav.spec().origin.x(), nav.spec().origin.y()), nav.spec().cell};
    for (const RoomMapAtShare& a : r.telemetry.room_at_share) {
      ShareScore sc = ScoreAtShare(a.map, a.robot, truth, scene->layout(), diffusion ? scoring.offline.get() : nullptr,
                                   scoring.min_floor, scoring.wall_rule, scoring.window_on_robot, scoring.min_prediction);
      sc.share = a.share, sc.observed = a.observed, sc.step = a.step;
      const auto lists = scoring.lists.find(classifier);
      if (lists != scoring.lists.end()) TrueRoomLists(a.map, scene->layout(), *lists->second, sc);
      e.at_share.push_back(sc);
    }
  }
}

// The table row of combination `c` (classifier, diffusion): means over its
// explorations (results[t] is tasks[t]'s), its curve and its shares.
EamEvalRow ComboRow(const EamEvalOptions& o, size_t c, const std::pair<std::string, int>& combo,
                    const std::vector<Task>& tasks, const std::vector<EamEvalEpisode>& results,
                    const std::vector<EvalHouse>& houses, SceneCache& scenes,
                    const std::map<std::string, std::shared_ptr<const agent::eam::RoomClassifier>>& lists) {
  const int points = o.max_steps / o.score_every;
  EamEvalRow row;
  row.classifier = combo.first;
  row.diffusion = combo.second != 0;
  std::vector<double> suc, epp, nl, prec, share;
  std::vector<const EamEvalEpisode*> scored;
  std::vector<std::vector<double>> sc(points), ec(points);
  double eam_s = 0.0, agent_s = 0.0, predict_s = 0.0;
  long steps = 0, calls = 0;
  int episodes = 0;
  for (size_t t = 0; t < tasks.size(); ++t) {
    if (tasks[t].combo != c) continue;
    const EamEvalEpisode& e = results[t];
    if (!e.failure.empty()) {
      ++row.failures;
      continue;
    }
    ++episodes;
    scored.push_back(&e);
    if (std::isfinite(e.suc)) suc.push_back(e.suc);
    if (std::isfinite(e.epp_exploring)) epp.push_back(e.epp_exploring);
    if (std::isfinite(e.suc_no_living)) nl.push_back(e.suc_no_living);
    if (std::isfinite(e.predicted_precision)) prec.push_back(e.predicted_precision);
    share.push_back(e.observed_share);
    eam_s += e.eam_s;
    agent_s += e.agent_s;
    predict_s += e.predict_s;
    steps += e.steps;
    calls += e.predictions;
    if (e.agent_s > row.slowest_episode_s) {
      row.slowest_episode_s = e.agent_s;
      row.slowest_episode = e.episode_id;
    }
    // The curve: the score at each step; an episode that ended keeps its final one.
    for (int k = 0; k < points; ++k) {
      const int step = (k + 1) * o.score_every;
      double s = std::nan(""), p = std::nan("");
      for (size_t j = 0; j < e.suc_curve.size(); ++j) {
        if (e.suc_curve[j].first > step) break;
        s = e.suc_curve[j].second;
        p = e.epp_curve[j].second;
      }
      if (step > e.steps) s = e.suc, p = e.epp;
      if (std::isfinite(s)) sc[k].push_back(s), ec[k].push_back(p);
    }
  }
  row.n = static_cast<int>(suc.size());
  row.suc = BootstrapMean(suc, o.seed + 11);
  row.epp = BootstrapMean(epp, o.seed + 12);
  row.suc_no_living = BootstrapMean(nl, o.seed + 13);
  row.predicted_precision = Mean(prec);
  row.observed_share = Mean(share);
  row.predictions_per_episode = episodes > 0 ? static_cast<double>(calls) / episodes : 0.0;
  row.predict_s_per_call = calls > 0 ? predict_s / calls : 0.0;
  row.eam_ms_per_step = steps > 0 ? 1000.0 * eam_s / steps : 0.0;
  row.agent_ms_per_step = steps > 0 ? 1000.0 * agent_s / steps : 0.0;
  for (int k = 0; k < points; ++k) {
    row.steps.push_back((k + 1) * o.score_every);
    row.suc_curve.push_back(Mean(sc[k]));
    row.epp_curve.push_back(Mean(ec[k]));
  }
  row.shares = ShareRows(scored, o.shares, o.seed);
  ListCeilingOf(row, houses, scenes, lists);
  return row;
}

}  // namespace

std::vector<EvalHouse> FirstHouses(const std::vector<std::string>& datasets, int houses, int per_house,
                                   const std::string& cache_dir) {
  const std::string cache = cache_dir.empty() ? scenes::DefaultCacheDir() : cache_dir;
  std::vector<EvalHouse> out;
  for (const std::string& entry : datasets) {
    // "name" or "name:episode file" (in the data set's folder).
    const size_t colon = entry.find(':');
    const std::string name = entry.substr(0, colon);
    const std::string file = colon == std::string::npos ? "episodes.jsonl.gz" : entry.substr(colon + 1);
    const std::string folder = scenes::DatasetFolder(name, cache);
    const fs::path episodes = fs::path(folder) / file;
    if (!fs::exists(episodes)) {
      throw Error("no episodes for data set '" + name + "' (looked for " + episodes.string() +
                  "); make them with zsonbench scenes build " + name + " and zsonbench episodes make " + name);
    }
    std::map<std::string, int> taken;
    for (const sim::Episode& e : sim::ReadEpisodes(episodes.string())) {
      auto it = taken.find(e.scene);
      if (it == taken.end()) {
        if (static_cast<int>(taken.size()) >= houses) continue;
        it = taken.emplace(e.scene, 0).first;
      }
      if (it->second >= per_house) continue;
      ++it->second;
      out.push_back({name, folder, e});
    }
  }
  return out;
}

std::shared_ptr<const sim::SceneModel> SceneCache::Get(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::shared_ptr<const sim::SceneModel> scene = scenes_[path].lock();
  if (!scene) {
    scene = sim::SceneModel::Load(path);
    scenes_[path] = scene;
  }
  return scene;
}

EamEvalReport EvaluateEam(const EamEvalOptions& o) {
  if (o.houses < 1 || o.max_steps < 1 || o.score_every < 1) throw Error("eval eam: houses, max steps and score_every must be >= 1");
  if (o.classifiers.empty() || o.diffusion.empty() || o.datasets.empty()) throw Error("eval eam: nothing to evaluate");
  const std::vector<EvalHouse> houses = FirstHouses(o.datasets, o.houses, 1, o.cache_dir);
  std::vector<std::pair<std::string, int>> combos;
  for (const std::string& c : o.classifiers) {
    for (int d : o.diffusion) combos.emplace_back(c, d);
  }
  // Fail early on a bad classifier name or model, not in every episode.
  for (const auto& [c, d] : combos) {
    agent::Params p = o.params;
    p["room_classifier"] = c;
    p["diffusion"] = d;
    agent::PolicyRegistry::Default().Make("eam-frontier", p);
  }
  for (size_t k = 0; k < o.shares.size(); ++k) {
    if (!(o.shares[k] > 0.0 && o.shares[k] <= 1.0) || (k > 0 && o.shares[k] <= o.shares[k - 1])) {
      throw Error("eval eam: observed shares must ascend within (0, 1]");
    }
  }
  ShareScoring scoring;
  scoring.min_floor = agent::Param(o.params, agent::EamParams(), "eam_min_floor");
  scoring.min_prediction = agent::Param(o.params, agent::EamParams(), "eam_min_prediction");
  scoring.wall_rule = agent::WallRuleFrom(o.params, agent::EamParams());
  scoring.window_on_robot = agent::Param(o.params, agent::EamParams(), "eam_window_on_robot") != 0.0;
  if (!o.shares.empty() && std::count(o.diffusion.begin(), o.diffusion.end(), 1) > 0) scoring.offline = OfflineInpainter(o.params);
  for (const auto& combo : combos) {
    if (scoring.lists.count(combo.first)) continue;
    agent::Params p = o.params;
    p["room_classifier"] = combo.first;
    std::shared_ptr<const agent::eam::RoomClassifier> c = agent::eam::LoadRoomClassifier(p);
    if (!c->reads_pixels()) scoring.lists.emplace(combo.first, std::move(c));
  }
  std::vector<Task> tasks;
  for (size_t h = 0; h < houses.size(); ++h) {
    for (size_t c = 0; c < combos.size(); ++c) tasks.push_back({h, c});
  }
  std::vector<EamEvalEpisode> results(tasks.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex log_mutex;
  SceneCache scenes;
  auto work = [&] {
    for (size_t t = next++; t < tasks.size(); t = next++) {
      const EvalHouse& h = houses[tasks[t].house];
      const auto& [classifier, diffusion] = combos[tasks[t].combo];
      Explore(o, h, classifier, diffusion, scenes, scoring, log_mutex, results[t]);
      const size_t finished = ++done;
      if (o.progress && (finished % 10 == 0 || finished == tasks.size())) {
        std::fprintf(stderr, "eval eam: %zu / %zu explorations\n", finished, tasks.size());
      }
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, o.workers); ++w) threads.emplace_back(work);
  for (auto& th : threads) th.join();

  EamEvalReport report;
  for (size_t c = 0; c < combos.size(); ++c) {
    report.rows.push_back(ComboRow(o, c, combos[c], tasks, results, houses, scenes, scoring.lists));
  }
  report.episodes = std::move(results);
  return report;
}

}  // namespace zsn::bench
