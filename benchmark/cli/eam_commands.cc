#include "benchmark/cli/eam_commands.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/eam/training/visual_train.h"
#include "agent/policies/policy.h"
#include "agent/sbert/bert.h"
#include "benchmark/cli/training_log.h"
#include "scenes/dataset/recipe.h"
#include "benchmark/harness/eam_eval.h"
#include "benchmark/harness/inpainter_pairs.h"
#include "agent/diffusion/training/plan_pairs.h"
#include "core/error.h"
#include "core/file_io.h"

namespace zsn::cli {
namespace {
namespace fs = std::filesystem;

struct EamArgs {
  bench::EamEvalOptions options;
  std::string datasets = "procgen-val:long.jsonl.gz,r2v-val";
  std::string classifiers = "sbert,sbert-base,naive-bayes";
  std::string diffusion = "on,off";
  std::string shares = "0.2,0.4,0.6,0.8";
  std::vector<std::string> params;
  std::string out = "results/eam-eval";
  bool json = false;
};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

double Pct(double v) { return std::isfinite(v) ? 100.0 * v : std::nan(""); }

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

void Plot(const bench::EamEvalReport& r, const std::string& out) {
  fs::create_directories(out);
  std::string dat = "# step, then suc epp (percent) per row:";
  for (const auto& row : r.rows) dat += " " + row.classifier + (row.diffusion ? "+diffusion" : "");
  dat += "\n";
  if (!r.rows.empty()) {
    for (size_t k = 0; k < r.rows[0].steps.size(); ++k) {
      dat += std::to_string(r.rows[0].steps[k]);
      for (const auto& row : r.rows) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " %.3f %.3f", Pct(row.suc_curve[k]), Pct(row.epp_curve[k]));
        dat += buf;
      }
      dat += "\n";
    }
  }
  api::WriteFileAtomic((fs::path(out) / "eam_curve.dat").string(), dat);
  std::string gp =
      "# SUC and EPP against steps, per (classifier, diffusion). Run: gnuplot eam_curve.gp\n"
      "set terminal pngcairo size 1200,480 font 'sans,11'\nset output 'eam_curve.png'\n"
      "set multiplot layout 1,2\nset xlabel 'steps'\nset key bottom right\nset grid\n";
  for (const char* what : {"SUC", "EPP"}) {
    gp += std::string("set ylabel '") + what + " (%)'\nset title '" + what + " while exploring'\nplot ";
    for (size_t i = 0; i < r.rows.size(); ++i) {
      const int col = 2 + 2 * static_cast<int>(i) + (std::string(what) == "EPP");
      gp += (i ? ", " : "") + std::string("'eam_curve.dat' using 1:") + std::to_string(col) + " with linespoints title '" +
            r.rows[i].classifier + (r.rows[i].diffusion ? " + diffusion" : "") + "'";
    }
    gp += "\n";
  }
  gp += "unset multiplot\n";
  api::WriteFileAtomic((fs::path(out) / "eam_curve.gp").string(), gp);
  if (std::system("gnuplot --version >/dev/null 2>&1") == 0) {
    const std::string cmd = "cd '" + out + "' && gnuplot eam_curve.gp";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "gnuplot failed on %s/eam_curve.gp\n", out.c_str());
  }
}

nlohmann::ordered_json ShareJson(const std::vector<bench::EamShareRow>& shares) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const bench::EamShareRow& s : shares) {
    out.push_back({{"share", s.share}, {"n", s.n}, {"epp", Finite(s.epp.mean)}, {"epp_lo", Finite(s.epp.lo)},
                   {"epp_hi", Finite(s.epp.hi)}, {"predicted_precision", Finite(s.precision)},
                   {"predicted_outside", Finite(s.outside)}, {"perfect_epp", Finite(s.perfect)},
                   {"offline_epp", Finite(s.offline_epp)}, {"offline_precision", Finite(s.offline_precision)},
                   {"wall_precision", Finite(s.wall_precision)}, {"wall_recall", Finite(s.wall_recall)},
                   {"input_rooms_right", Finite(s.input_rooms_right)}, {"suc", Finite(s.suc)},
                   {"true_rooms_suc", Finite(s.true_rooms_suc)}, {"empty_rooms", Finite(s.empty_rooms)}});
  }
  return out;
}

// One row per (exploration, share reached).
std::string SharesCsv(const bench::EamEvalReport& r) {
  std::string csv = "dataset,episode_id,classifier,diffusion,share,observed,step,epp,predicted_precision,"
                    "predicted_outside,perfect_epp,offline_epp,offline_precision,wall_precision,wall_recall,"
                    "input_rooms_right,suc,true_rooms_suc,empty_rooms\n";
  for (const auto& e : r.episodes) {
    for (const bench::ShareScore& s : e.at_share) {
      char buf[400];
      std::snprintf(buf, sizeof buf, "%.2f,%.6f,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", s.share,
                    s.observed, s.step, s.epp, s.precision, s.outside, s.perfect, s.offline_epp, s.offline_precision,
                    s.wall_precision, s.wall_recall, s.input_rooms_right, s.suc, s.true_rooms_suc, s.empty_rooms);
      csv += e.dataset + "," + e.episode_id + "," + e.classifier + "," + (e.diffusion ? "1" : "0") + "," + buf;
    }
  }
  return csv;
}

void PrintShares(const bench::EamEvalReport& r) {
  std::printf("\nEPP at fixed observed shares (a prediction made the first step the share is reached), beside the "
              "perfect predictor and the same inpainter given the true plan on the same seen area (offline); the agent's SUC "
              "then, its SUC were its regions the true rooms (each with the object cells it found there) and the "
              "share of its observed room cells in rooms where it found no object\n");
  std::printf("%-12s %-9s %5s %3s  %-20s %-7s %-8s %-9s %-12s %-9s %-9s %-9s %-6s %-9s %-6s\n", "classifier", "diffusion",
              "share", "n", "EPP %", "prec %", "out %", "perfect %", "offline %", "off prec", "walls P/R", "input ok", "SUC %",
              "rooms SUC", "empty");
  for (const auto& row : r.rows) {
    for (const bench::EamShareRow& s : row.shares) {
      char epp[32], walls[24];
      std::snprintf(epp, sizeof epp, "%.1f [%.1f, %.1f]", Pct(s.epp.mean), Pct(s.epp.lo), Pct(s.epp.hi));
      std::snprintf(walls, sizeof walls, "%.0f/%.0f", Pct(s.wall_precision), Pct(s.wall_recall));
      std::printf("%-12s %-9s %5.0f %3d  %-20s %-7.1f %-8.1f %-9.1f %-12.1f %-9.1f %-9s %-9.1f %-6.1f %-9.1f %-6.1f\n",
                  row.classifier.c_str(), row.diffusion ? "on" : "off", 100.0 * s.share, s.n, epp, Pct(s.precision),
                  Pct(s.outside), Pct(s.perfect), Pct(s.offline_epp), Pct(s.offline_precision), walls,
                  Pct(s.input_rooms_right), Pct(s.suc), Pct(s.true_rooms_suc), Pct(s.empty_rooms));
    }
  }
}

// NAME=VALUE policy parameters.
agent::Params ParseParams(const std::vector<std::string>& given) {
  agent::Params out;
  for (const std::string& p : given) {
    const size_t eq = p.find('=');
    if (eq == std::string::npos) throw Error("--param " + p + ": expected NAME=VALUE");
    out[p.substr(0, eq)] = agent::ParamValue::Parse(p.substr(eq + 1));
  }
  return out;
}

void Run(EamArgs& a) {
  a.options.datasets = SplitList(a.datasets);
  a.options.classifiers = SplitList(a.classifiers);
  a.options.shares.clear();
  for (const std::string& x : SplitList(a.shares)) {
    char* end = nullptr;
    const double v = std::strtod(x.c_str(), &end);
    if (end == x.c_str() || *end != '\0') throw Error("--shares: '" + x + "' is not a number");
    a.options.shares.push_back(v);
  }
  a.options.diffusion.clear();
  for (const std::string& d : SplitList(a.diffusion)) {
    if (d == "on") a.options.diffusion.push_back(1);
    else if (d == "off") a.options.diffusion.push_back(0);
    else throw Error("--diffusion: '" + d + "' is neither on nor off");
  }
  a.options.params = ParseParams(a.params);
  const bench::EamEvalReport r = bench::EvaluateEam(a.options);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& row : r.rows) {
    rows.push_back({{"classifier", row.classifier}, {"diffusion", row.diffusion}, {"n", row.n},
                    {"suc", Finite(row.suc.mean)}, {"suc_lo", Finite(row.suc.lo)}, {"suc_hi", Finite(row.suc.hi)},
                    {"epp", Finite(row.epp.mean)}, {"epp_lo", Finite(row.epp.lo)}, {"epp_hi", Finite(row.epp.hi)},
                    {"suc_no_living", Finite(row.suc_no_living.mean)},
                    {"predicted_precision", Finite(row.predicted_precision)},
                    {"observed_share", Finite(row.observed_share)},
                    {"predictions_per_episode", row.predictions_per_episode},
                    {"predict_s_per_call", row.predict_s_per_call}, {"eam_ms_per_step", row.eam_ms_per_step},
                    {"agent_ms_per_step", row.agent_ms_per_step}, {"slowest_episode", row.slowest_episode},
                    {"slowest_episode_s", row.slowest_episode_s}, {"failures", row.failures},
                    {"list_ceiling_area", Finite(row.list_ceiling_area)},
                    {"list_ceiling_rooms", Finite(row.list_ceiling_rooms)}, {"at_share", ShareJson(row.shares)}});
  }
  fs::create_directories(a.out);
  std::string csv = "dataset,episode_id,classifier,diffusion,steps,suc,epp,epp_exploring,suc_no_living,"
                    "predicted_precision,observed_share,predictions,failure\n";
  for (const auto& e : r.episodes) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,", e.steps, e.suc, e.epp, e.epp_exploring, e.suc_no_living,
                  e.predicted_precision, e.observed_share, e.predictions);
    csv += e.dataset + "," + e.episode_id + "," + e.classifier + "," + (e.diffusion ? "1" : "0") + "," + buf + "\"" +
           e.failure + "\"\n";
  }
  api::WriteFileAtomic((fs::path(a.out) / "episodes.csv").string(), csv);
  api::WriteFileAtomic((fs::path(a.out) / "shares.csv").string(), SharesCsv(r));
  api::WriteFileAtomic((fs::path(a.out) / "table.json").string(), rows.dump(1) + "\n");
  Plot(r, a.out);
  if (a.json) {
    std::printf("%s\n", rows.dump(1).c_str());
    return;
  }
  std::printf("EAM component validation: %zu houses (%s), explore-only, at most %d steps; 95%% bootstrap intervals\n",
              r.episodes.size() / std::max<size_t>(1, r.rows.size()), a.datasets.c_str(), a.options.max_steps);
  std::printf("%-12s %-9s %3s  %-20s %-20s %-8s %-8s %-7s %-9s %-9s %-9s\n", "classifier", "diffusion", "n", "SUC %",
              "EPP %", "SUC-LR %", "prec %", "seen %", "calls/ep", "s/call", "eam ms/st");
  for (const auto& row : r.rows) {
    char suc[32], epp[32];
    std::snprintf(suc, sizeof suc, "%.1f [%.1f, %.1f]", Pct(row.suc.mean), Pct(row.suc.lo), Pct(row.suc.hi));
    std::snprintf(epp, sizeof epp, "%.1f [%.1f, %.1f]", Pct(row.epp.mean), Pct(row.epp.lo), Pct(row.epp.hi));
    std::printf("%-12s %-9s %3d  %-20s %-20s %-8.1f %-8.1f %-7.1f %-9.1f %-9.3f %-9.2f\n", row.classifier.c_str(),
                row.diffusion ? "on" : "off", row.n, suc, epp, Pct(row.suc_no_living.mean), Pct(row.predicted_precision),
                Pct(row.observed_share), row.predictions_per_episode, row.predict_s_per_call, row.eam_ms_per_step);
  }
  for (const auto& row : r.rows) {
    if (std::isfinite(row.list_ceiling_area)) {
      std::printf("%s on the true rooms' whole object lists: %.1f%% of the floor area, %.1f%% of the rooms right\n",
                  row.classifier.c_str(), Pct(row.list_ceiling_area), Pct(row.list_ceiling_rooms));
    }
  }
  for (const auto& row : r.rows) {
    std::printf("slowest %s/%s: %s, %.1f s of agent time; %d failed\n", row.classifier.c_str(),
                row.diffusion ? "on" : "off", row.slowest_episode.c_str(), row.slowest_episode_s, row.failures);
  }
  std::printf("SUC at the end of the exploration; EPP the mean of its scores while exploring (every %d steps). ",
              a.options.score_every);
  std::printf("SUC-LR: SUC without living-room cells; prec: predicted cells of the right type. Rows, table.json and "
              "the SUC/EPP curve in %s\n", a.out.c_str());
  PrintShares(r);
}

struct VisualArgs {
  std::string train = "procgen-train,r2v-train";
  std::string val = "procgen-val";
  int houses = 88;         // per training set, the held-out ones included
  int select_houses = 8;   // of those, per training set, held out to choose the epoch
  int val_houses = 30;
  int frames = 40;      // per house
  agent::eam::VisualTrainOptions train_options;
  agent::eam::VisualRoomConfig net;
  int threads = 2;
  std::string cache;
  std::string out = "agent/eam/models/visual_room";
};

void TrainVisual(const VisualArgs& a) {
  agent::sbert::SetTorchThreads(a.threads);
  fs::create_directories(a.out);
  TrainingLog log_file((fs::path(a.out) / "training_log.txt").string(), "");
  auto log = [&](const std::string& line) { log_file(line); };
  log("zsonbench train visual-room --train " + a.train + " --houses " + std::to_string(a.houses) + " --select-houses " +
      std::to_string(a.select_houses) + " --frames " + std::to_string(a.frames) + " --val " + a.val + " --val-houses " +
      std::to_string(a.val_houses) + " --epochs " + std::to_string(a.train_options.epochs) + " --seed " +
      std::to_string(a.train_options.seed));
  const std::string cache = a.cache.empty() ? scenes::DefaultCacheDir() : a.cache;
  agent::eam::VisualFrameOptions fo;
  fo.frames_per_house = a.frames;
  fo.seed = a.train_options.seed;
  fo.net = a.net;
  // Each training set's last select_houses houses choose the epoch; the
  // validation set only scores the chosen model.
  std::vector<agent::eam::VisualSample> train, select, val;
  for (const std::string& set : SplitList(a.train)) {
    if (set.rfind("procgen-test", 0) == 0) throw Error("train visual-room: procgen-test is held back for the paper's tables");
    std::vector<agent::eam::VisualSample> s = agent::eam::RenderRoomFrames(scenes::DatasetFolder(set, cache), a.houses, fo, log);
    std::vector<agent::eam::VisualSample> held;
    if (a.select_houses < 1) throw Error("train visual-room: --select-houses must be at least 1 (the epoch is chosen on them)");
    try {
      agent::eam::HoldOutHouses(s, a.select_houses, &held);
    } catch (const Error& e) {
      throw Error("train visual-room: " + set + ": --select-houses " + std::to_string(a.select_houses) + " of --houses " +
                  std::to_string(a.houses) + ": " + e.what());
    }
    log(set + ": " + std::to_string(s.size()) + " frames to train on, " + std::to_string(held.size()) +
        " of its last " + std::to_string(a.select_houses) + " houses to choose the epoch");
    train.insert(train.end(), s.begin(), s.end());
    select.insert(select.end(), held.begin(), held.end());
  }
  fo.seed = a.train_options.seed + 1;
  for (const std::string& set : SplitList(a.val)) {
    const std::vector<agent::eam::VisualSample> s = agent::eam::RenderRoomFrames(scenes::DatasetFolder(set, cache), a.val_houses, fo, log);
    log(set + " (validation): " + std::to_string(s.size()) + " frames");
    val.insert(val.end(), s.begin(), s.end());
  }
  std::vector<int> per(api::kNumRoomTypes, 0);
  for (const auto& s : train) ++per[s.room];
  std::string mix = "training frames per room:";
  for (int k = 0; k < api::kNumRoomTypes; ++k) {
    if (per[k]) mix += " " + std::string(api::RoomTypeName(static_cast<api::RoomType>(k))) + " " + std::to_string(per[k]);
  }
  log(mix);
  agent::eam::VisualTrainReport report;
  const auto model = agent::eam::TrainVisualRoom(train, select, a.net, a.train_options, log, &report);
  std::vector<std::vector<int>> confusion;
  const double top1 = agent::eam::VisualTop1(*model, val, &confusion);
  // The majority class of the training frames, the floor to beat.
  const int majority = static_cast<int>(std::max_element(per.begin(), per.end()) - per.begin());
  int majority_right = 0;
  for (const auto& s : val) majority_right += s.room == majority;
  char buf[400];
  std::snprintf(buf, sizeof buf, "best epoch %d on the held-out training houses (top-1 %.1f%%, %zu frames): %s top-1 %.1f%% "
                "(%zu frames, not used to choose; majority class %s: %.1f%%), train %.1f%%; %lld parameters",
                report.best_epoch, 100.0 * report.val_top1, select.size(), a.val.c_str(), 100.0 * top1, val.size(),
                std::string(api::RoomTypeName(static_cast<api::RoomType>(majority))).c_str(),
                val.empty() ? 0.0 : 100.0 * majority_right / val.size(), 100.0 * report.train_top1,
                static_cast<long long>(model->parameters()));
  log(buf);
  for (int t = 0; t < api::kNumRoomTypes; ++t) {
    int n = 0;
    for (int v : confusion[t]) n += v;
    if (n == 0) continue;
    std::snprintf(buf, sizeof buf, "  %-12s %4d frames, recall %.1f%%", std::string(api::RoomTypeName(static_cast<api::RoomType>(t))).c_str(),
                  n, 100.0 * confusion[t][t] / n);
    log(buf);
  }
  model->Save(a.out, {{"val_top1", std::to_string(top1)}, {"select_top1", std::to_string(report.val_top1)},
                      {"houses", std::to_string(a.houses)}, {"select_houses", std::to_string(a.select_houses)},
                      {"train", a.train}, {"val", a.val}});
  log("saved to " + a.out);
}

struct PairArgs {
  bench::PairOptions options;
  std::string datasets = "procgen-train,r2v-train";
  std::string classifiers = "sbert,naive-bayes";
  std::string out = ".cache/zsonbench/eam-pairs.bin";
  std::vector<std::string> params;
};

void MakePairs(PairArgs& a) {
  a.options.datasets = SplitList(a.datasets);
  a.options.classifiers = SplitList(a.classifiers);
  a.options.params = ParseParams(a.params);
  const bench::PairReport r = bench::MakeInpainterPairs(a.options);
  if (fs::path(a.out).has_parent_path()) fs::create_directories(fs::path(a.out).parent_path());
  agent::diffusion::WritePlanPairs(a.out, r.pairs);
  std::printf("%zu pairs from %d explorations (%d failed, %d maps with too little known skipped) written to %s\n",
              r.pairs.size(), r.explorations, r.failures, r.skipped, a.out.c_str());
  if (r.failures > 0) throw Error("train eam-pairs: " + std::to_string(r.failures) + " explorations failed");
}

}  // namespace

void AddEamCommands(CLI::App& train, CLI::App& eval) {
  auto v = std::make_shared<VisualArgs>();
  auto* t = train.add_subcommand("visual-room", "train the frame room classifier of the GLIP-EAM ablation (room_classifier=visual)");
  t->add_option("--train", v->train, "data sets to render training frames in (built with zsonbench scenes build)")->capture_default_str();
  t->add_option("--val", v->val, "data sets whose frames score the chosen model (not used to choose it)")->capture_default_str();
  t->add_option("--select-houses", v->select_houses, "of each training set's houses, the last this many held out to "
                "choose the epoch on")->capture_default_str();
  t->add_option("--houses", v->houses, "houses per training set (the first in name order), the held-out ones included")
      ->capture_default_str();
  t->add_option("--val-houses", v->val_houses, "houses per validation set")->capture_default_str();
  t->add_option("--frames", v->frames, "frames per house")->capture_default_str();
  t->add_option("--epochs", v->train_options.epochs, "epochs")->capture_default_str();
  t->add_option("--lr", v->train_options.lr, "learning rate")->capture_default_str();
  t->add_option("--seed", v->train_options.seed, "seed")->capture_default_str();
  t->add_option("--threads", v->threads, "libtorch threads")->capture_default_str();
  t->add_option("--cache", v->cache, "where the data sets live (default $ZSN_CACHE or .cache/zsonbench)");
  t->add_option("--out", v->out, "the model's folder")->capture_default_str();
  t->callback([v] { TrainVisual(*v); });

  auto pa = std::make_shared<PairArgs>();
  auto* p = train.add_subcommand("eam-pairs", "the inpainter's training pairs from the EAM's own maps on training houses "
                                              "(for zsonbench train diffusion --eam-pairs)");
  p->add_option("--datasets", pa->datasets, "training data sets (comma-separated)")->capture_default_str();
  p->add_option("--houses", pa->options.houses, "houses per data set")->capture_default_str();
  p->add_option("--starts", pa->options.starts, "episodes (starts) per house")->capture_default_str();
  p->add_option("--classifiers", pa->classifiers, "room classifiers, one per start in turn")->capture_default_str();
  p->add_option("--max-steps", pa->options.max_steps, "step budget of one exploration")->capture_default_str();
  p->add_option("-j,--workers", pa->options.workers, "worker threads")->capture_default_str();
  p->add_option("--seed", pa->options.seed, "the agent's seed")->capture_default_str();
  p->add_option("--out", pa->out, "the pairs file")->capture_default_str();
  p->add_option("--param", pa->params, "NAME=VALUE for an eam-frontier parameter (repeatable; the eam_wall_* rule "
                "must be the one the model will be used with)");
  p->callback([pa] { MakePairs(*pa); });

  auto a = std::make_shared<EamArgs>();
  auto* e = eval.add_subcommand("eam", "the EAM's component validation: SUC and EPP per room classifier, diffusion on/off");
  e->add_option("--datasets", a->datasets, "data sets (comma-separated), each NAME or NAME:EPISODE_FILE")
      ->capture_default_str();
  e->add_option("--houses", a->options.houses, "houses per data set (each house's first episode's start)")
      ->capture_default_str();
  e->add_option("--classifiers", a->classifiers, "room classifiers (comma-separated)")->capture_default_str();
  e->add_option("--diffusion", a->diffusion, "on, off or on,off")->capture_default_str();
  e->add_option("--max-steps", a->options.max_steps, "step budget of one exploration")->capture_default_str();
  e->add_option("--score-every", a->options.score_every, "steps between scores of the curve")->capture_default_str();
  e->add_option("--shares", a->shares, "observed shares of the navigable area at which EPP is scored (comma-separated; "
                "\"\": none)")->capture_default_str();
  e->add_option("-j,--workers", a->options.workers, "worker threads")->capture_default_str();
  e->add_option("--param", a->params, "NAME=VALUE for an eam-frontier parameter (repeatable)");
  e->add_option("--seed", a->options.seed, "the agent's seed")->capture_default_str();
  e->add_option("--out", a->out, "folder for episodes.csv, table.json and the curve")->capture_default_str();
  e->add_flag("--json", a->json, "print the table as JSON rows");
  e->callback([a] { Run(*a); });
}

}  // namespace zsn::cli
