// Speed of the agent's mapping (issue: navigation stack, section 7), on the
// frames of a real drive: the frontier policy's first 200 steps of an episode
// in a furnished procedural house (Sweet Home 3D models), at 160x120.
//   BM_MapIntegrate/1   OccupancyMap::Integrate per frame, re-projecting only
//                       the square the frame's rays reach (the default)
//   BM_MapIntegrate/0   the same, re-projecting the whole octree each frame
//   BM_Frontiers        FindFrontiers on the map after the drive
// Items are frames; the map is rebuilt from empty in every iteration, so a
// figure is the mean over a drive whose map grows from nothing.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "agent/mapping/frontiers.h"
#include "agent/mapping/occupancy_map.h"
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
  for (auto _ : state) {
    agent::OccupancyMap map(d.frames.front().pose, c);
    for (const api::Observation& o : d.frames) map.Integrate(o, d.sensor);
    benchmark::DoNotOptimize(map.grid().data);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(d.frames.size()));
  state.counters["frames"] = static_cast<double>(d.frames.size());
}
BENCHMARK(BM_MapIntegrate)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_Frontiers(benchmark::State& state) {
  const Drive& d = TheDrive();
  agent::OccupancyMap map(d.frames.front().pose);
  for (const api::Observation& o : d.frames) map.Integrate(o, d.sensor);
  for (auto _ : state) benchmark::DoNotOptimize(agent::FindFrontiers(map, d.frames.back().pose));
}
BENCHMARK(BM_Frontiers)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
