// Speed of the agent's mapping (issue: navigation stack, section 7), on the
// frames of a real drive: the frontier policy's first 200 steps of an episode
// in a furnished procedural house (Sweet Home 3D models), at 160x120.
//   BM_MapIntegrate/1/1/1 OccupancyMap::Integrate per frame, the 2D grid kept
//                       from the octree's changes (the default) and read every frame
//   BM_MapIntegrate/1/5/1 the same, the grid read every 5 frames (as the loop plans)
//   BM_MapIntegrate/1/R/0 the grid re-projected from the octree's leaves in the
//                       squares the rays reached when it is read (every R frames)
//   BM_MapIntegrate/0/1/0 re-projecting the whole octree at every read
//   BM_Frontiers        FindFrontiers on the map after the drive
// Items are frames; the map is rebuilt from empty in every iteration, so a
// figure is the mean over a drive whose map grows from nothing.
#include <benchmark/benchmark.h>

#include "agent/planning/tsp.h"
#include "agent/reasoning/embedded.h"

#include <memory>
#include <vector>

#include "agent/eam/eam.h"
#include "agent/eam/room_classifiers.h"
#include "agent/mapping/frontiers.h"
#include "agent/sbert/bert.h"
#include "agent/mapping/occupancy_map.h"
#include "agent/planning/grid_planner.h"
#include "core/grid_search.h"

#include <opencv2/imgproc.hpp>
#include "agent/policies/policy.h"
#include "scenes/furnish/furnisher.h"
#include "scenes/mesh/furniture_models.h"
#include "scenes/procgen/house_generator.h"
#include "sim/env/env.h"
#include "sim/env/episode.h"

namespace {

using namespace zsn;

struct Drive {
  std::vector<api::Observation> frames;
  api::SensorSpec sensor;
};

const Drive& TheDrive() {
  static const Drive drive = [] {
    scenes::Layout layout = scenes::GenerateHouse(1002);
    scenes::Furnish(layout, 1002);
    auto catalog = scenes::FurnitureCatalog::Load();
    scenes::AssignModels(layout, *catalog, 1002);
    scenes::HouseMeshOptions o;
    o.models = catalog.get();
    o.triangle_budget = 60000;
    auto scene = sim::SceneModel::FromLayout(layout, scenes::BuildHouseMesh(layout, o));
    sim::EpisodeSpec spec;
    spec.per_scene = 1;
    spec.seed = 5;
    spec.min_d0 = 8.0;
    const std::vector<sim::Episode> eps = sim::MakeEpisodes(*scene, "bench.scene.json", spec);
    if (eps.empty()) throw std::runtime_error("agent_bench: no episode in the benchmark house");
    sim::EnvConfig ec;
    ec.max_steps = 200;
    sim::Env env(scene, ec);
    Drive d;
    d.sensor = ec.sensor;
    api::Observation obs = env.Reset(eps.front());
    auto policy = agent::PolicyRegistry::Default().Make("frontier", {});
    agent::Task task;
    task.target = eps.front().target;
    task.sensor = ec.sensor;
    task.seed = 1;
    policy->Reset(task, obs);
    d.frames.push_back(obs);
    while (!env.done()) {
      obs = env.Step(policy->Act(obs));
      d.frames.push_back(obs);
    }
    return d;
  }();
  return drive;
}

void BM_MapIntegrate(benchmark::State& state) {
  const Drive& d = TheDrive();
  agent::OccupancyMapConfig c;
  c.project_window = state.range(0) != 0;
  c.incremental = state.range(2) != 0;
  for (auto _ : state) {
    agent::OccupancyMap map(d.frames.front().pose, c);
    const int read_every = static_cast<int>(state.range(1));
    for (size_t i = 0; i < d.frames.size(); ++i) {
      map.Integrate(d.frames[i], d.sensor);
      if ((i + 1) % read_every == 0) benchmark::DoNotOptimize(map.grid().data);  // the planner reads the grid
    }
    benchmark::DoNotOptimize(map.grid().data);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(d.frames.size()));
  state.counters["frames"] = static_cast<double>(d.frames.size());
}
// {window projection, frames between reads of the 2D grid, incremental}: the
// loop reads the grid when it plans (every 5 steps by default).
BENCHMARK(BM_MapIntegrate)
    ->Args({1, 1, 1})
    ->Args({1, 5, 1})
    ->Args({1, 1, 0})
    ->Args({1, 5, 0})
    ->Args({0, 1, 0})
    ->Unit(benchmark::kMillisecond);

// The EAM's update per frame without inpainter calls (issue: EAM, section 6):
// the object layer, the scene description classified by the shipped
// fine-tuned SBERT (cached per description, as in an episode), the room
// evidence, and every propagate_every frames the occupancy read and the
// propagation sweeps. The occupancy map is integrated outside the timing.
// Items are frames; the EAM starts empty in every iteration.
void BM_EamUpdate(benchmark::State& state) {
  const Drive& d = TheDrive();
  zsn::agent::sbert::SetTorchThreads(1);
  const auto classifier = agent::eam::LoadRoomClassifier("sbert");
  agent::OccupancyMap map(d.frames.front().pose);
  std::vector<agent::MapFrame> frames;
  for (const api::Observation& o : d.frames) {
    map.Integrate(o, d.sensor);
    frames.push_back(map.frame());
    frames.back().grid = frames.back().grid.clone();
    frames.back().trail = frames.back().trail.clone();
  }
  for (auto _ : state) {
    agent::eam::EnvironmentalAttributesMap eam(map, {}, classifier, nullptr);
    for (size_t i = 0; i < d.frames.size(); ++i) {
      eam.Update(d.frames[i], d.sensor, d.frames[i].detections, [&] { return frames[i]; });
    }
    benchmark::DoNotOptimize(eam.stats());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(d.frames.size()));
  state.counters["frames"] = static_cast<double>(d.frames.size());
}
BENCHMARK(BM_EamUpdate)->Unit(benchmark::kMillisecond);

void BM_Frontiers(benchmark::State& state) {
  const Drive& d = TheDrive();
  agent::OccupancyMap map(d.frames.front().pose);
  for (const api::Observation& o : d.frames) map.Integrate(o, d.sensor);
  for (auto _ : state) benchmark::DoNotOptimize(agent::FindFrontiers(map, d.frames.back().pose));
}
BENCHMARK(BM_Frontiers)->Unit(benchmark::kMillisecond);

// One plan step of the loop on the worst house shape seen: a long, narrow,
// many-door house (a 44 m corridor 1 m wide with 22 rooms of 3 m x 2 m off it
// through 0.8 m doors), the corridor and every other room explored, the rest
// unknown, on the full 48 m map. The step: clearance transform, traversable
// cells, the weighted search from the robot at one end, the frontiers priced
// on it, and the search from the farthest frontier's waypoint (what the
// follower then follows). Work is capped by cells settled, never by time.
agent::MapFrame LongNarrowHouse() {
  agent::MapFrame f;
  f.resolution = 0.1;
  f.grid = cv::Mat(480, 480, CV_8U, cv::Scalar(static_cast<int>(agent::Cell::kUnknown)));
  const auto free = static_cast<int>(agent::Cell::kFree), wall = static_cast<int>(agent::Cell::kObstacle);
  const cv::Rect corridor(20, 230, 440, 10);
  f.grid(cv::Rect(corridor.x - 1, corridor.y - 1, corridor.width + 2, corridor.height + 2)).setTo(wall);
  f.grid(corridor).setTo(free);
  for (int i = 0; i < 22; ++i) {
    const int x = 20 + i * 20;
    const bool north = i % 2 == 0;
    const cv::Rect room(x, north ? 200 : 241, 20, 29);
    f.grid(cv::Rect(room.x - 1, room.y - 1, room.width + 2, room.height + 2)).setTo(wall);
    f.grid(room).setTo(i % 4 < 2 ? free : static_cast<int>(agent::Cell::kUnknown));
    f.grid(cv::Rect(x + 6, north ? 229 : 240, 8, 1)).setTo(free);  // the door
  }
  f.grid(corridor).setTo(free);
  return f;
}

void BM_PlanStepLongNarrowHouse(benchmark::State& state) {
  const agent::MapFrame f = LongNarrowHouse();
  const api::Pose robot{f.Center({25, 235}).x(), f.Center({25, 235}).y(), 0.0};
  size_t frontiers = 0;
  for (auto _ : state) {
    const cv::Mat not_obstacle = f.grid != static_cast<int>(agent::Cell::kObstacle);
    cv::Mat dist;
    cv::distanceTransform(not_obstacle, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const cv::Mat traversable = (f.grid == static_cast<int>(agent::Cell::kFree)) & (dist > 1.8);
    agent::GridPlannerConfig gc;
    const cv::Mat w = agent::ClearanceWeight(dist, gc);
    agent::GridPlanner planner(traversable, w, f.origin, {robot.x, robot.y}, gc);
    const auto found = agent::FindFrontiersOnField(f, planner.field().cost, {});
    frontiers = found.size();
    if (!found.empty()) {
      benchmark::DoNotOptimize(
          api::WeightedDistances(traversable, {found.back().waypoint_cell}, 0.1, w, gc.max_settled).cost.data);
    }
  }
  state.counters["frontiers"] = static_cast<double>(frontiers);
}
BENCHMARK(BM_PlanStepLongNarrowHouse)->Unit(benchmark::kMillisecond);

// One environment-level question to the embedded reasoner: 10 frontiers with
// room vectors and objects near them (MHR's decision, without the TSP).
void BM_EmbeddedFrontierQuestion(benchmark::State& state) {
  auto reasoner = agent::reasoning::EmbeddedReasoner::Make({});
  agent::reasoning::Request q;
  q.question = agent::reasoning::Question::kFrontiers;
  q.target = api::ObjectCategory::kToilet;
  for (int i = 1; i <= 10; ++i) {
    agent::reasoning::Candidate c;
    c.id = i;
    c.path_length = 1.5 * i;
    c.rooms.assign(api::kNumRoomTypes, 0.0);
    c.rooms[i % api::kNumRoomTypes] = 0.7;
    c.rooms[(i + 3) % api::kNumRoomTypes] = 0.3;
    c.objects = {api::ObjectCategory::kSink, api::ObjectCategory::kChair};
    q.candidates.push_back(c);
  }
  for (auto _ : state) benchmark::DoNotOptimize(reasoner->Ask(q));
}
BENCHMARK(BM_EmbeddedFrontierQuestion)->Unit(benchmark::kMicrosecond);

// The exact tour of the robot and N goal points (Held-Karp up to 12).
void BM_TspOpenTour(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)) + 1;
  Rng rng(3);
  std::vector<std::pair<double, double>> p;
  for (int i = 0; i < n; ++i) p.emplace_back(rng.Uniform(0, 20), rng.Uniform(0, 20));
  std::vector<std::vector<double>> cost(n, std::vector<double>(n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) cost[i][j] = std::hypot(p[i].first - p[j].first, p[i].second - p[j].second);
  }
  for (auto _ : state) benchmark::DoNotOptimize(agent::SolveOpenTour(cost));
}
BENCHMARK(BM_TspOpenTour)->Arg(4)->Arg(12)->Arg(30)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
