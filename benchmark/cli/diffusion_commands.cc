#include "benchmark/cli/diffusion_commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agent/diffusion/training/evaluate.h"
#include "agent/diffusion/model.h"
#include "agent/diffusion/training/plan_data.h"
#include "agent/diffusion/training/train.h"
#include "benchmark/cli/training_log.h"
#include "scenes/layout/file_io.h"
#include "benchmark/harness/progress.h"
#include "core/error.h"

namespace zsn::cli {
namespace {

namespace fs = std::filesystem;
using namespace agent::diffusion;

const char* kModel = "agent/diffusion/models/floorplan";
const char* kProcgenTrain = "scenes/recipes/procgen-train.toml";
const char* kProcgenVal = "scenes/recipes/procgen-val.toml";

std::string R2vPlans(const std::string& data) { return (fs::path(data) / "r2v-floorplans" / "plans").string(); }

// The training plans: R2V train split and the first `houses` procgen-train
// houses, with their draw weights (procgen gets `procgen_share` of the draws).
struct TrainSet {
  std::vector<PlanGrid> grids;
  std::vector<double> weights;
  int r2v_houses = 0, r2v_grids = 0, procgen_grids = 0;
};

TrainSet ReadTrainSet(const std::string& data, int procgen_houses, double procgen_share) {
  TrainSet s;
  const std::vector<scenes::Layout> r2v = ReadR2vSplit(R2vPlans(data), "train");
  s.r2v_houses = static_cast<int>(r2v.size());
  for (const scenes::Layout& l : r2v) {
    for (PlanGrid& g : TrainingWindows(l)) s.grids.push_back(std::move(g));
  }
  s.r2v_grids = static_cast<int>(s.grids.size());
  if (procgen_houses > 0) {
    for (const scenes::Layout& l : GenerateRecipe(kProcgenTrain, procgen_houses)) {
      for (PlanGrid& g : TrainingWindows(l)) s.grids.push_back(std::move(g));
    }
  }
  s.procgen_grids = static_cast<int>(s.grids.size()) - s.r2v_grids;
  const double share = s.procgen_grids > 0 ? procgen_share : 0.0;
  for (int i = 0; i < static_cast<int>(s.grids.size()); ++i) {
    s.weights.push_back(i < s.r2v_grids ? (1 - share) / std::max(1, s.r2v_grids) : share / s.procgen_grids);
  }
  return s;
}

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// loss.dat + loss.gp beside the model, and loss.png when gnuplot is there.
std::string WriteLossPlot(const std::string& dir, const std::vector<LossPoint>& curve) {
  std::string dat = "# step loss seconds\n";
  for (const LossPoint& p : curve) {
    char line[96];
    std::snprintf(line, sizeof line, "%d %.6f %.1f\n", p.step, p.loss, p.seconds);
    dat += line;
  }
  scenes::WriteFileAtomic((fs::path(dir) / "loss.dat").string(), dat);
  const std::string gp =
      "# Training loss of the floor-plan diffusion model. Run: gnuplot loss.gp\n"
      "set terminal pngcairo size 800,480 font ',11'\nset output 'loss.png'\n"
      "set xlabel 'step'\nset ylabel 'cross-entropy of the clean plan'\nset logscale y\nset grid\n"
      "plot 'loss.dat' using 1:2 with lines lw 2 title 'training loss (mean over the log interval)'\n";
  scenes::WriteFileAtomic((fs::path(dir) / "loss.gp").string(), gp);
  if (std::system("gnuplot --version >/dev/null 2>&1") != 0) return "gnuplot not found: loss.dat and loss.gp written";
  const std::string cmd = "cd " + ShellQuote(dir) + " && gnuplot loss.gp";
  if (std::system(cmd.c_str()) != 0) throw Error("gnuplot failed on " + dir + "/loss.gp");
  return "loss curve: " + (fs::path(dir) / "loss.png").string();
}

struct TrainArgs {
  std::string data = "../shared/data", out = kModel;
  int procgen_houses = 400;
  double procgen_share = 0.25;
  int threads = 2;
  ModelConfig model;
  TrainOptions train;
  std::string eam_pairs;  // pairs of the EAM's own maps (zsonbench train eam-pairs)
};

void Train(const TrainArgs& a) {
  SetDiffusionThreads(a.threads);
  fs::create_directories(a.out);
  const std::string log_path = (fs::path(a.out) / "training_log.txt").string();
  TrainingLog log_file(log_path);
  auto log = [&](const std::string& line) { log_file(line); };
  log("zsonbench train diffusion --seed " + std::to_string(a.train.seed) + " --steps " + std::to_string(a.train.steps) +
      " --batch " + std::to_string(a.train.batch) + " --procgen-houses " + std::to_string(a.procgen_houses) +
      " --procgen-share " + std::to_string(a.procgen_share) + " --known-weight " + std::to_string(a.train.known_weight) +
      " --channels " + std::to_string(a.model.base_channels) + " --lr " + std::to_string(a.train.lr) + " --threads " +
      std::to_string(a.threads) + (a.eam_pairs.empty() ? "" : " --eam-pairs " + a.eam_pairs + " --pair-share " +
      std::to_string(a.train.pair_share)) + (a.train.init.empty() ? "" : " --init " + a.train.init));
  const TrainSet set = ReadTrainSet(a.data, a.procgen_houses, a.procgen_share);
  log("plans: " + std::to_string(set.r2v_houses) + " R2V train houses (" + std::to_string(set.r2v_grids) +
      " grids) + " + std::to_string(set.procgen_grids) + " procgen-train windows from " +
      std::to_string(a.procgen_houses) + " houses; grid " + std::to_string(a.model.size) + " x " +
      std::to_string(a.model.size) + " cells of " + std::to_string(a.model.cell) + " m");
  std::vector<ObservedPlan> pairs;
  if (!a.eam_pairs.empty()) {
    pairs = ReadPlanPairs(a.eam_pairs);
    log("pairs of the EAM's maps: " + std::to_string(pairs.size()) + " from " + a.eam_pairs + ", " +
        std::to_string(a.train.pair_share) + " of the draws");
  }
  TrainResult r = TrainDiffusion(set.grids, set.weights, a.model, a.train, log, pairs);
  log("parameters: " + std::to_string(r.model->parameters()));
  r.model->Save(a.out, {{"trained_by", "zsonbench train diffusion"}, {"seed", std::to_string(a.train.seed)}});
  log("model saved to " + a.out);
  log(WriteLossPlot(a.out, r.curve));
}

// --- evaluation ---------------------------------------------------------

struct EvalArgs {
  std::string data = "../shared/data", model = kModel, plans, pictures;
  std::vector<std::string> sets = {"r2v-val", "procgen-val"};
  int limit = 0, picture_count = 3, prior_procgen_houses = 100, threads = 2;
  bool json = false, repaint_only = true;
  EvalOptions eval;
  SamplerOptions sampler;
};

struct NamedSet {
  std::string name;
  PlanSet set;
};

NamedSet LoadSet(const EvalArgs& a, const std::string& which) {
  NamedSet n;
  n.name = which;
  if (which == "r2v-val") {
    n.set = RasterizeAll("r2v", ReadR2vSplit(R2vPlans(a.data), "val"));
  } else if (which == "procgen-val") {
    n.set = RasterizeAll("procgen", GenerateRecipe(kProcgenVal, 0));
  } else {
    throw Error("eval inpaint: unknown set " + which + " (r2v-val, procgen-val, or give --plans DIR)");
  }
  if (a.limit > 0 && static_cast<int>(n.set.grids.size()) > a.limit) n.set.grids.resize(a.limit);
  return n;
}

cv::Vec3b Colour(uint8_t c) {
  static const cv::Vec3b kRooms[kNumRooms] = {
      {180, 119, 31}, {232, 199, 174}, {14, 127, 255},  {120, 187, 255}, {44, 160, 44},
      {138, 223, 152}, {40, 39, 214},  {150, 152, 255}, {189, 103, 148}, {213, 176, 197},
      {75, 86, 140},  {148, 156, 196}, {194, 119, 227}, {127, 127, 127}, {34, 189, 188}};  // BGR
  if (IsRoom(c)) return kRooms[c];
  if (c == kWall) return {30, 30, 30};
  if (c == kDoor) return {0, 215, 255};
  if (c == kOutside) return {255, 255, 255};
  return {200, 200, 200};  // unknown
}

cv::Mat Draw(const PlanGrid& g, int scale) {
  cv::Mat img(g.size, g.size, CV_8UC3);
  for (int r = 0; r < g.size; ++r) {
    for (int c = 0; c < g.size; ++c) img.at<cv::Vec3b>(r, c) = Colour(g.at(r, c));
  }
  cv::Mat big;
  cv::resize(img, big, cv::Size(), scale, scale, cv::INTER_NEAREST);
  return big;
}

// observed | nearest-room fill | diffusion | truth, with the unobserved floor of
// the predictions drawn as the predicted room type over the observed plan.
void WritePicture(const std::string& path, const PlanGrid& truth, const Observation& obs,
                  const std::vector<std::pair<std::string, RoomPrediction>>& preds) {
  constexpr int kScale = 5;
  std::vector<cv::Mat> panels = {Draw(obs.known, kScale)};
  std::vector<std::string> titles = {"observed " + std::to_string(static_cast<int>(std::lround(obs.fraction * 100))) + "%"};
  for (const auto& [name, p] : preds) {
    PlanGrid g = obs.known;
    for (size_t i = 0; i < g.cells.size(); ++i) {
      if (g.cells[i] == kUnknown && IsRoom(truth.cells[i])) g.cells[i] = static_cast<uint8_t>(p.Argmax(static_cast<int>(i)));
    }
    panels.push_back(Draw(g, kScale));
    titles.push_back(name);
  }
  panels.push_back(Draw(truth, kScale));
  titles.push_back("truth");
  const int w = panels[0].cols, h = panels[0].rows, top = 22, gap = 6;
  cv::Mat canvas(h + top, static_cast<int>(panels.size()) * (w + gap) - gap, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < panels.size(); ++i) {
    const int x = static_cast<int>(i) * (w + gap);
    panels[i].copyTo(canvas(cv::Rect(x, top, w, h)));
    cv::putText(canvas, titles[i], cv::Point(x + 4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  if (!cv::imwrite(path, canvas)) throw IoError("cannot write " + path);
}

std::string Pct(double v) {
  if (std::isnan(v)) return "   -  ";
  char b[16];
  std::snprintf(b, sizeof b, "%5.1f%%", 100 * v);
  return b;
}

void Eval(const EvalArgs& a) {
  SetDiffusionThreads(a.threads);
  std::shared_ptr<const DiffusionModel> model = DiffusionModel::Load(a.model);
  if (model->config().size != kGridSize || std::abs(model->config().cell - kCellSize) > 1e-9) {
    throw FormatError(a.model + ": the model's grid is not " + std::to_string(kGridSize) + " cells of " +
                      std::to_string(kCellSize) + " m");
  }
  // Priors from the same train plans the model learnt from (R2V train and procgen-train).
  std::fprintf(stderr, "counting priors on the train plans...\n");
  const TrainSet train = ReadTrainSet(a.data, a.prior_procgen_houses, 0.25);
  const PlanPriors priors = CountPriors(train.grids);
  // RePaint alone (no conditioning) tells the network the observation only by
  // its replacement, which at one step is a 1%-amplitude copy: its row runs
  // at least 10 steps (docs/diffusion.md "One step").
  SamplerOptions repaint_sampler = a.sampler;
  repaint_sampler.steps = std::max(repaint_sampler.steps, 10);
  const std::unique_ptr<Inpainter> nearest = MakeNearestRoomFill(), majority = MakeMajorityFill(priors),
                                   adjacency = MakeAdjacencyFill(priors),
                                   diffusion = MakeDiffusionInpainter(model, a.sampler),
                                   repaint_only = MakeRepaintOnlyInpainter(model, repaint_sampler);
  // The fills first (the best of them is the bar), then the diffusion model
  // without and with the observation fed to the U-Net.
  std::vector<const Inpainter*> methods = {majority.get(), nearest.get(), adjacency.get()};
  const int kFills = 3;
  if (a.repaint_only) methods.push_back(repaint_only.get());
  methods.push_back(diffusion.get());
  const int kDiffusion = static_cast<int>(methods.size()) - 1;

  std::vector<NamedSet> sets;
  if (!a.plans.empty()) {
    NamedSet n;
    std::string source;
    const std::vector<scenes::Layout> layouts = ReadPlanFolder(a.plans, &source);
    n.name = a.plans;
    n.set = RasterizeAll(source, layouts);
    if (a.limit > 0 && static_cast<int>(n.set.grids.size()) > a.limit) n.set.grids.resize(a.limit);
    sets.push_back(std::move(n));
  } else {
    for (const std::string& s : a.sets) sets.push_back(LoadSet(a, s));
  }
  nlohmann::json out = {{"model", a.model},
                        {"sampler", {{"steps", a.sampler.steps}, {"resample", a.sampler.resample},
                                     {"samples", a.sampler.samples}, {"seed", a.sampler.seed}}},
                        {"repaint_only_steps", repaint_sampler.steps},
                        {"masks_per_plan", a.eval.masks_per_plan},
                        {"observed", {a.eval.min_fraction, a.eval.max_fraction}},
                        {"sets", nlohmann::json::array()}};
  for (const NamedSet& s : sets) {
    if (s.set.grids.empty()) throw Error("eval inpaint: no plans in " + s.name);
    std::unique_ptr<bench::Progress> progress;
    const EvalReport r = EvaluateInpainters(s.set.grids, methods, a.eval, [&](int done, int total) {
      if (!progress) progress = std::make_unique<bench::Progress>(s.name, static_cast<size_t>(total), true, "cases");
      progress->Tick(static_cast<size_t>(done));
    });
    int best_fill = 0;
    for (int m = 1; m < kFills; ++m) {
      if (r.methods[m].accuracy > r.methods[best_fill].accuracy) best_fill = m;
    }
    const auto [dlo, dhi] = PairedDifference(r, kDiffusion, best_fill, a.eval.seed);
    const double diff = r.methods[kDiffusion].accuracy - r.methods[best_fill].accuracy;
    nlohmann::json js = {{"set", s.name},
                         {"plans", r.plans},
                         {"plans_read", s.set.plans},
                         {"plans_without_floor", s.set.rejected},
                         {"plans_cropped", s.set.cropped},
                         {"cases", r.cases.size()},
                         {"cases_by_observed", r.cases_by_fraction},
                         {"methods", nlohmann::json::array()},
                         {"diffusion_minus_best_fill", {{"fill", r.methods[best_fill].name}, {"accuracy", diff},
                                                        {"interval", {dlo, dhi}}}}};
    for (const MethodScore& m : r.methods) {
      js["methods"].push_back({{"name", m.name},
                               {"accuracy", m.accuracy},
                               {"accuracy_interval", {m.accuracy_lo, m.accuracy_hi}},
                               {"pooled_accuracy", m.pooled_accuracy},
                               {"epp", m.epp},
                               {"accuracy_by_observed", m.by_fraction},
                               {"seconds_per_case", m.seconds_per_case}});
    }
    out["sets"].push_back(js);
    if (!a.json) {
      std::printf("\n%s: %d plans (%d cut to the %.0f m window), %zu cases, observed %.0f-%.0f%% of the house\n",
                  s.name.c_str(), r.plans, s.set.cropped, kGridSize * kCellSize, r.cases.size(),
                  100 * a.eval.min_fraction, 100 * a.eval.max_fraction);
      std::printf("  accuracy over the unobserved floor cells (mean over cases, 95%% interval), EPP\n");
      const std::string repaint_steps =
          a.repaint_only ? ", diffusion-repaint-only: " + std::to_string(repaint_sampler.steps) + " steps" : "";
      std::printf("  diffusion: %d steps x %d samples%s\n", a.sampler.steps, a.sampler.samples, repaint_steps.c_str());
      std::printf("  %-16s %7s %17s %8s %7s | by observed share: 20-30  30-40  40-50  50-60%% | %9s\n", "method",
                  "acc", "interval", "pooled", "EPP", "s/case");
      for (const MethodScore& m : r.methods) {
        std::printf("  %-16s %7s [%6s, %6s] %8s %7s |                   %s %s %s %s | %9.4f\n", m.name.c_str(),
                    Pct(m.accuracy).c_str(), Pct(m.accuracy_lo).c_str(), Pct(m.accuracy_hi).c_str(),
                    Pct(m.pooled_accuracy).c_str(), Pct(m.epp).c_str(), Pct(m.by_fraction[0]).c_str(),
                    Pct(m.by_fraction[1]).c_str(), Pct(m.by_fraction[2]).c_str(), Pct(m.by_fraction[3]).c_str(),
                    m.seconds_per_case);
      }
      std::printf("  diffusion - best fill (%s): %+.1f points [%+.1f, %+.1f] (paired bootstrap)\n",
                  r.methods[best_fill].name.c_str(), 100 * diff, 100 * dlo, 100 * dhi);
    }
    if (!a.pictures.empty()) {
      fs::create_directories(a.pictures);
      const int n = std::min<int>(a.picture_count, static_cast<int>(s.set.grids.size()));
      for (int i = 0; i < n; ++i) {
        // Spread the pictures over the set; the mask of the plan's first case.
        const PlanGrid& truth = s.set.grids[static_cast<size_t>(i) * s.set.grids.size() / n];
        const Observation obs = Explore(truth, 0.4, a.eval.seed + static_cast<uint64_t>(i));
        const std::string file =
            (fs::path(a.pictures) / (fs::path(s.name).filename().string() + "-" + std::to_string(i) + ".png")).string();
        WritePicture(file, truth, obs, {{"nearest room", nearest->Inpaint(obs.known)},
                                        {"diffusion", diffusion->Inpaint(obs.known)}});
        if (!a.json) std::printf("  picture: %s (%s)\n", file.c_str(), truth.name.c_str());
      }
    }
  }
  if (a.json) std::printf("%s\n", out.dump(1).c_str());
}

}  // namespace

void AddDiffusionCommands(CLI::App& train, CLI::App& eval) {
  auto ta = std::make_shared<TrainArgs>();
  auto* t = train.add_subcommand("diffusion", "train the floor-plan diffusion model from scratch (R2V train + procgen)");
  t->add_option("--data", ta->data, "the shared data folder (r2v-floorplans/plans)")->capture_default_str();
  t->add_option("--out", ta->out, "model directory (config.json, model.safetensors, training_log.txt, loss plot)")
      ->capture_default_str();
  t->add_option("--steps", ta->train.steps, "training steps")->capture_default_str();
  t->add_option("--batch", ta->train.batch, "plans per step")->capture_default_str();
  t->add_option("--lr", ta->train.lr, "peak learning rate")->capture_default_str();
  t->add_option("--seed", ta->train.seed, "seed")->capture_default_str();
  t->add_option("--channels", ta->model.base_channels, "U-Net channels at full resolution")->capture_default_str();
  t->add_option("--procgen-houses", ta->procgen_houses, "procgen-train houses added to the R2V train plans")
      ->capture_default_str();
  t->add_option("--procgen-share", ta->procgen_share, "share of the draws that are procgen plans")->capture_default_str();
  t->add_option("--known-weight", ta->train.known_weight, "loss weight of the observed cells (unobserved: 1)")
      ->capture_default_str();
  t->add_option("--threads", ta->threads, "libtorch threads")->capture_default_str();
  t->add_option("--eam-pairs", ta->eam_pairs, "pairs of the EAM's own maps and their plans (zsonbench train eam-pairs)");
  t->add_option("--pair-share", ta->train.pair_share, "share of the draws that are such pairs")->capture_default_str();
  t->add_option("--init", ta->train.init, "a model directory to start from (fine-tuning)");
  t->add_option("--log-every", ta->train.log_every, "steps between log lines")->capture_default_str();
  t->callback([ta] { Train(*ta); });

  auto ea = std::make_shared<EvalArgs>();
  auto* e = eval.add_subcommand("inpaint", "floor-plan inpainting on held-out plans: diffusion against simple fills");
  e->add_option("--data", ea->data, "the shared data folder")->capture_default_str();
  e->add_option("--model", ea->model, "diffusion model directory")->capture_default_str();
  e->add_option("--set", ea->sets, "held-out sets: r2v-val, procgen-val")->capture_default_str();
  e->add_option("--plans", ea->plans, "evaluate a folder of plans instead (*.layout.json, R2V *.txt, RPLAN *.json)");
  e->add_option("--limit", ea->limit, "at most this many plans per set (0 = all)")->capture_default_str();
  e->add_option("--masks", ea->eval.masks_per_plan, "exploration masks per plan")->capture_default_str();
  e->add_option("--min-observed", ea->eval.min_fraction, "least observed share of the house")->capture_default_str();
  e->add_option("--max-observed", ea->eval.max_fraction, "most observed share of the house")->capture_default_str();
  e->add_option("--seed", ea->eval.seed, "seed of the masks")->capture_default_str();
  e->add_option("--steps", ea->sampler.steps, "DDIM steps (the RePaint-only row runs at least 10)")->capture_default_str();
  e->add_option("--resample", ea->sampler.resample, "RePaint passes per step")->capture_default_str();
  e->add_option("--samples", ea->sampler.samples, "samples averaged per inpainting")->capture_default_str();
  e->add_option("--threads", ea->threads, "libtorch threads")->capture_default_str();
  e->add_option("--pictures", ea->pictures, "write observed / predicted / truth pictures to this folder");
  e->add_option("--picture-count", ea->picture_count, "pictures per set")->capture_default_str();
  e->add_flag("--json", ea->json, "the same figures as JSON");
  e->add_flag("!--no-repaint-only", ea->repaint_only, "leave out the RePaint-only row (the U-Net without the observation)");
  e->callback([ea] { Eval(*ea); });
}

}  // namespace zsn::cli
