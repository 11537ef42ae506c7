#include "benchmark/cli/sim_commands.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "scenes/topdown/topdown.h"
#include "core/error.h"
#include "sim/env/env.h"
#include "sim/env/episode.h"
#include "sim/env/habitat_episodes.h"
#include "sim/env/scene_model.h"
#include "agent/policies/policy.h"
#include "benchmark/metrics/metrics.h"
#include "benchmark/harness/run_episode.h"

namespace zsn::cli {
namespace fs = std::filesystem;
namespace {

api::Pose ParsePose(const std::string& text) {
  api::Pose p;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> p.x >> c1 >> p.y >> c2 >> p.yaw) || c1 != ',' || c2 != ',') {
    throw Error("--pose: expected x,y,yaw (metres, metres, radians), got '" + text + "'");
  }
  return p;
}

api::SensorSpec ParseSize(const std::string& text) {
  api::SensorSpec s;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> s.width >> x >> s.height) || x != 'x' || s.width <= 0 || s.height <= 0) {
    throw Error("--size: expected WIDTHxHEIGHT such as 640x480, got '" + text + "'");
  }
  return s;
}

void WritePng(const std::string& path, const cv::Mat& m) {
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", m, png)) throw IoError(path + ": PNG encoding failed");
  scenes::WriteFileAtomic(path, std::string(png.begin(), png.end()));
}

// The observation's images and the simulator's instance ids of the same frame.
void WriteObservation(const std::string& stem, const api::Observation& o, const api::Image<uint32_t>& instance) {
  cv::Mat rgb(o.rgb.height, o.rgb.width, CV_8UC3, const_cast<uint8_t*>(o.rgb.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WritePng(stem + "_rgb.png", bgr);
  // Depth as 16-bit millimetres.
  cv::Mat depth(o.depth.height, o.depth.width, CV_32F, const_cast<float*>(o.depth.data.data()));
  cv::Mat mm;
  depth.convertTo(mm, CV_16U, 1000.0);
  WritePng(stem + "_depth.png", mm);
  // Instance ids as 16-bit values.
  cv::Mat ids(instance.height, instance.width, CV_32S, const_cast<uint32_t*>(instance.data.data()));
  cv::Mat ids16;
  ids.convertTo(ids16, CV_16U);
  WritePng(stem + "_instance.png", ids16);
}

// The navigable cell nearest the middle of the largest room: a default start.
api::Pose DefaultStart(const sim::SceneModel& scene) {
  const scenes::Layout& l = scene.layout();
  if (l.rooms.empty()) throw Error(scene.path() + ": no rooms");
  const auto largest = std::max_element(l.rooms.begin(), l.rooms.end(), [](const auto& a, const auto& b) {
    return scenes::Area(a.polygon) < scenes::Area(b.polygon);
  });
  const scenes::Vec2 c = scenes::Centroid(largest->polygon);
  std::vector<cv::Point> cells;
  cv::findNonZero(scene.nav().navigable(), cells);
  if (cells.empty()) throw Error(scene.path() + ": nothing is navigable");
  cv::Point best = cells[0];
  double best_d = 1e18;
  for (const cv::Point& p : cells) {
    const double d = (scene.nav().spec().Center(p.x, p.y) - c).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = p;
    }
  }
  const scenes::Vec2 p = scene.nav().spec().Center(best.x, best.y);
  return {p.x(), p.y(), 0.0};
}

struct RenderArgs {
  std::string scene, pose, size = "640x480", out = "results/render";
};

struct DriveArgs {
  std::string scene, actions, start, size = "160x120", out = "results/drive";
  bool frames = true;
};

struct EpisodeArgs {
  std::string dataset, out, targets = "hm3d-6";
  double min_d0 = 1.0, max_d0 = 1e9;
  int per_scene = 10;
  uint64_t seed = 0;
};

void RunRender(const RenderArgs& a) {
  const auto scene = sim::SceneModel::Load(a.scene);
  sim::EnvConfig c;
  c.sensor = ParseSize(a.size);
  sim::Env env(scene, c);
  sim::Episode e;
  e.id = "render";
  e.start = a.pose.empty() ? DefaultStart(*scene) : ParsePose(a.pose);
  const api::Observation o = env.Reset(e);
  fs::create_directories(a.out);
  WriteObservation((fs::path(a.out) / "view").string(), o, env.instance());
  std::cout << a.out << "/view_{rgb,depth,instance}.png at (" << e.start.x << ", " << e.start.y << ", " << e.start.yaw
            << ")\n";
}

void RunDrive(const DriveArgs& a) {
  const auto scene = sim::SceneModel::Load(a.scene);
  sim::EnvConfig c;
  c.sensor = ParseSize(a.size);
  sim::Env env(scene, c);
  sim::Episode e;
  e.id = "drive";
  e.start = a.start.empty() ? DefaultStart(*scene) : ParsePose(a.start);
  fs::create_directories(a.out);
  api::Observation o = env.Reset(e);
  if (a.frames) WriteObservation((fs::path(a.out) / "frame_000").string(), o, env.instance());
  int i = 0;
  for (char ch : a.actions) {
    const auto act = api::ActionFromLetter(ch);
    if (!act) throw Error(std::string("--actions: unknown action letter '") + ch + "' (wanted F, L, R or S)");
    if (env.done()) break;
    o = env.Step(*act);
    ++i;
    if (a.frames) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d", i);
      WriteObservation((fs::path(a.out) / name).string(), o, env.instance());
    }
  }
  // The trajectory on the top-down picture.
  scenes::TopDownOptions td;
  cv::Mat img = scenes::DrawTopDown(scene->layout(), td);
  std::vector<cv::Point> path;
  for (const api::Pose& p : env.trajectory()) {
    const cv::Point2d q = scenes::TopDownPixel(scene->layout(), td, {p.x, p.y});
    path.emplace_back(cvRound(q.x), cvRound(q.y));
  }
  cv::polylines(img, path, false, cv::Scalar(200, 40, 200), 2, cv::LINE_AA);
  cv::circle(img, path.front(), 6, cv::Scalar(0, 160, 0), cv::FILLED, cv::LINE_AA);
  cv::circle(img, path.back(), 6, cv::Scalar(0, 0, 200), cv::FILLED, cv::LINE_AA);
  WritePng((fs::path(a.out) / "trajectory.png").string(), img);
  std::printf("%d steps, %d collisions, path %.2f m, end (%.2f, %.2f, %.2f); %s/trajectory.png\n", env.steps(),
              env.collisions(), env.path_length(), env.trajectory().back().x, env.trajectory().back().y,
              env.trajectory().back().yaw, a.out.c_str());
}

void RunEpisodes(const EpisodeArgs& a) {
  const std::string folder = scenes::DatasetFolder(a.dataset);
  const std::string manifest_path = (fs::path(folder) / "dataset.json").string();
  if (!fs::exists(manifest_path)) {
    throw Error(a.dataset + ": no data set there (no dataset.json); make it with zsonbench scenes build " + a.dataset);
  }
  const auto targets = api::TargetSet(a.targets);
  if (!targets) throw Error("--targets: unknown target set '" + a.targets + "' (wanted hm3d-6, mp3d-21 or all)");
  const nlohmann::json manifest = nlohmann::json::parse(scenes::ReadFile(manifest_path));
  sim::EpisodeSpec spec;
  spec.targets = *targets;
  spec.min_d0 = a.min_d0;
  spec.max_d0 = a.max_d0;
  spec.per_scene = a.per_scene;
  spec.seed = a.seed;
  std::vector<sim::Episode> all;
  int scenes_without = 0;
  for (const auto& h : manifest.at("houses")) {
    const std::string name = h.at("name").get<std::string>();
    const auto scene = sim::SceneModel::Load((fs::path(folder) / (name + ".scene.json")).string());
    auto eps = sim::MakeEpisodes(*scene, name + ".scene.json", spec);
    if (eps.empty()) ++scenes_without;
    all.insert(all.end(), eps.begin(), eps.end());
  }
  const std::string out = a.out.empty() ? (fs::path(folder) / "episodes.jsonl.gz").string() : a.out;
  sim::WriteEpisodes(out, all);
  std::vector<double> d0;
  for (const auto& e : all) d0.push_back(e.d0);
  std::sort(d0.begin(), d0.end());
  std::printf("%s: %zu episodes over %zu scenes (%d scenes gave none)", out.c_str(), all.size(),
              manifest.at("houses").size(), scenes_without);
  if (!d0.empty()) {
    std::printf("; d0 m: min %.1f, median %.1f, max %.1f; over 15 m: %.1f%%", d0.front(), d0[d0.size() / 2], d0.back(),
                100.0 * std::count_if(d0.begin(), d0.end(), [](double d) { return d > 15.0; }) / d0.size());
  }
  std::printf("\n");
}

struct RunArgs {
  std::string dataset, episodes, policy = "frontier";
  int limit = 0;
  std::vector<std::string> params;
  uint64_t seed = 0;
};

void RunEpisodesWithPolicy(const RunArgs& a) {
  const std::string folder = scenes::DatasetFolder(a.dataset);
  const std::string file = a.episodes.empty() ? (fs::path(folder) / "episodes.jsonl.gz").string() : a.episodes;
  std::vector<sim::Episode> eps = sim::ReadEpisodes(file);
  if (a.limit > 0 && static_cast<int>(eps.size()) > a.limit) eps.resize(a.limit);
  bench::EpisodeSettings settings;
  settings.policy = a.policy;
  for (const std::string& kv : a.params) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) throw Error("--param: expected NAME=VALUE, got '" + kv + "'");
    settings.params[kv.substr(0, eq)] = agent::ParamValue::Parse(kv.substr(eq + 1));
  }
  agent::PolicyRegistry::Default().Make(settings.policy, settings.params);  // bad names stop here, before any work
  std::map<std::string, std::shared_ptr<const sim::SceneModel>> scenes_loaded;
  std::vector<double> sr, spl, soft, dtg;
  std::printf("%-28s %-12s %6s %6s %5s %6s %6s  %s\n", "episode", "target", "d0", "steps", "S", "SPL", "DTG", "stop");
  for (const sim::Episode& e : eps) {
    auto& scene = scenes_loaded[e.scene];
    if (!scene) scene = sim::SceneModel::Load((fs::path(folder) / e.scene).string());
    settings.seed = a.seed ^ scenes::Fnv1a64(e.id);
    const bench::EpisodeResult r = bench::RunEpisode(scene, e, settings);
    const bench::EpisodeMetrics& m = r.metrics;
    sr.push_back(m.success);
    spl.push_back(m.spl);
    soft.push_back(m.soft_spl);
    dtg.push_back(std::isfinite(m.dtg) ? m.dtg : e.d0);
    std::printf("%-28s %-12s %6.1f %6d %5d %6.3f %6.2f  %s\n", e.id.c_str(),
                std::string(api::ObjectCategoryName(e.target)).c_str(), e.d0, r.outcome.steps, m.success ? 1 : 0, m.spl,
                m.dtg, r.failure.empty() ? r.stop_reason.c_str() : ("error: " + r.failure).c_str());
  }
  auto show = [&](const char* name, const std::vector<double>& v, double scale) {
    const bench::MeanInterval mi = bench::BootstrapMean(v, 1);
    std::printf("%s %.1f [%.1f, %.1f]  ", name, scale * mi.mean, scale * mi.lo, scale * mi.hi);
  };
  std::printf("\n%s on %zu episodes: ", a.policy.c_str(), eps.size());
  show("SR%", sr, 100);
  show("SPL%", spl, 100);
  show("SoftSPL%", soft, 100);
  show("DTG m", dtg, 1);
  std::printf("(95%% bootstrap intervals)\n");
}

}  // namespace

void WriteFirstPersonView(const std::string& scene_path, const std::string& png) {
  const auto scene = sim::SceneModel::Load(scene_path);
  sim::EnvConfig c;
  c.sensor = api::SensorSpec::Habitat();
  sim::Env env(scene, c);
  sim::Episode e;
  e.id = "view";
  e.start = DefaultStart(*scene);
  const api::Observation o = env.Reset(e);
  cv::Mat rgb(o.rgb.height, o.rgb.width, CV_8UC3, const_cast<uint8_t*>(o.rgb.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WritePng(png, bgr);
}

void AddSimCommands(CLI::App& app) {
  auto ra = std::make_shared<RenderArgs>();
  auto* r = app.add_subcommand("render", "render RGB, depth and instance PNGs of a scene from a pose");
  r->add_option("SCENE", ra->scene, "a .scene.json file")->required();
  r->add_option("--pose", ra->pose, "x,y,yaw (default: the middle of the largest room, facing +x)");
  r->add_option("--size", ra->size, "WIDTHxHEIGHT")->capture_default_str();
  r->add_option("--out", ra->out, "output folder")->capture_default_str();
  r->callback([ra] { RunRender(*ra); });

  auto da = std::make_shared<DriveArgs>();
  auto* d = app.add_subcommand("drive", "drive the robot by a string of actions; write the trajectory and frames");
  d->add_option("SCENE", da->scene, "a .scene.json file")->required();
  d->add_option("--actions", da->actions, "F forward 0.25 m, L / R turn 30 degrees, S stop; e.g. FFLFFR")->required();
  d->add_option("--start", da->start, "x,y,yaw (default: the middle of the largest room)");
  d->add_option("--size", da->size, "WIDTHxHEIGHT of the frames")->capture_default_str();
  d->add_option("--out", da->out, "output folder")->capture_default_str();
  d->add_flag("!--no-frames", da->frames, "write only the trajectory picture");
  d->callback([da] { RunDrive(*da); });

  auto ea = std::make_shared<EpisodeArgs>();
  auto* eps = app.add_subcommand("episodes", "ObjectNav episode sets");
  eps->require_subcommand(1);
  auto* make = eps->add_subcommand("make", "write a gzipped JSON-lines episode set for a data set of scenes");
  make->add_option("DATASET", ea->dataset, "a data set name in the cache (procgen-val) or its folder")->required();
  make->add_option("--targets", ea->targets, "hm3d-6, mp3d-21 or all")->capture_default_str();
  make->add_option("--min-d0", ea->min_d0, "shortest start geodesic, metres (long-range: 15)")->capture_default_str();
  make->add_option("--max-d0", ea->max_d0, "longest start geodesic, metres");
  make->add_option("--per-scene", ea->per_scene, "episodes per scene")->capture_default_str();
  make->add_option("--seed", ea->seed, "seed")->capture_default_str();
  make->add_option("--out", ea->out, "output file (default: <data set>/episodes.jsonl.gz)");
  make->callback([ea] { RunEpisodes(*ea); });

  auto ra2 = std::make_shared<RunArgs>();
  auto* run = eps->add_subcommand("run", "run a policy on an episode set, one episode after another, and print metrics");
  run->add_option("DATASET", ra2->dataset, "the data set the episodes belong to")->required();
  run->add_option("--episodes", ra2->episodes, "episode file (default: <data set>/episodes.jsonl.gz)");
  run->add_option("--policy", ra2->policy, "a policy name (zsonbench policies)")->capture_default_str();
  run->add_option("--param", ra2->params, "NAME=VALUE for a policy parameter (repeatable)");
  run->add_option("--limit", ra2->limit, "only the first N episodes");
  run->add_option("--seed", ra2->seed, "the agent's seed")->capture_default_str();
  run->callback([ra2] { RunEpisodesWithPolicy(*ra2); });

  struct ConvertArgs {
    std::string in, out, scene_prefix;
    bool habitat = false;
  };
  auto xa = std::make_shared<ConvertArgs>();
  auto* ex = eps->add_subcommand("export", "write an episode set in Habitat-Lab's ObjectNav format (docs/habitat.md)");
  ex->add_option("FILE", xa->in, "a zsonbench episode file (.jsonl.gz)")->required();
  ex->add_option("OUT", xa->out, "the Habitat dataset to write (.json.gz)")->required();
  ex->add_flag("--habitat", xa->habitat, "Habitat-Lab's ObjectNavDatasetV1 format (the one format for now)")->required();
  ex->add_option("--scene-prefix", xa->scene_prefix, "put before each scene's mesh name in scene_id (e.g. procgen-val/)");
  ex->callback([xa] {
    const std::vector<sim::Episode> e = sim::ReadEpisodes(xa->in);
    sim::WriteHabitatEpisodes(xa->out, e, xa->scene_prefix);
    std::printf("%s: %zu episodes in Habitat's ObjectNav format\n", xa->out.c_str(), e.size());
  });
  auto ia = std::make_shared<ConvertArgs>();
  auto* im = eps->add_subcommand("import", "read a Habitat-Lab ObjectNav episode set into zsonbench's format");
  im->add_option("FILE", ia->in, "a Habitat ObjectNav dataset (.json.gz or .json)")->required();
  im->add_option("OUT", ia->out, "the zsonbench episode file to write (.jsonl.gz)")->required();
  im->add_flag("--habitat", ia->habitat, "the input is Habitat-Lab's ObjectNavDatasetV1 format")->required();
  im->callback([ia] {
    const std::vector<sim::Episode> e = sim::ReadHabitatEpisodes(ia->in);
    sim::WriteEpisodes(ia->out, e);
    std::printf("%s: %zu episodes (scenes named X.scene.json beside the episode file's data set)\n", ia->out.c_str(),
                e.size());
  });
}

}  // namespace zsn::cli
