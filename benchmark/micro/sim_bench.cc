// Speed of the simulator (issue: simulator, section 8). Each figure is run
// beside its bare limit in the same process:
//   BM_Render/<w>/<h>/<cull> our frame: RGB + instance ids + depth, with readbacks
//                           (cull 1: parts outside the frustum left out, the default; 0: all drawn)
//   BM_BareDraw/<w>/<h>     the same triangles, constant colour, RGBA + depth readback
//   BM_EnvStep              Env::Step at 160x120 (physics + render), one thread
//   BM_EnvStepWorkers/N     N Envs stepping at once in N threads of one process (items/s = total steps/s)
//   BM_PhysicsStep          RobotWorld::Act(move_forward / turn) alone
//   BM_GeodesicField        one multi-source geodesic field over the house grid (8-connected)
//   BM_AnyAngleField        the same field any-angle (the ground truth's since issue 28)
//   BM_NavGridBuild         the whole ground-truth grid (navigable, view points)
// on a furnished procedural house with Sweet Home 3D models at about 60k triangles.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <chrono>

#include "scenes/furnish/furnisher.h"
#include "scenes/mesh/furniture_models.h"
#include "scenes/procgen/house_generator.h"
#include "core/grid_search.h"
#include "sim/env/env.h"
#include "sim/render/bare_draw.h"
#include "sim/render/renderer.h"

namespace {

using namespace zsn;

struct House {
  scenes::Layout layout;
  scenes::HouseMesh mesh;
  std::shared_ptr<const sim::SceneModel> scene;
  api::Pose view;  // a pose looking across the largest room
};

const House& TheHouse() {
  static const House house = [] {
    House h;
    h.layout = scenes::GenerateHouse(1002);
    scenes::Furnish(h.layout, 1002);
    auto catalog = scenes::FurnitureCatalog::Load();
    scenes::AssignModels(h.layout, *catalog, 1002);
    scenes::HouseMeshOptions o;
    o.models = catalog.get();
    o.triangle_budget = 60000;
    h.mesh = scenes::BuildHouseMesh(h.layout, o);
    h.scene = sim::SceneModel::FromLayout(h.layout, h.mesh);
    std::vector<cv::Point> cells;
    cv::findNonZero(h.scene->nav().navigable(), cells);
    const scenes::Vec2 p = h.scene->nav().spec().Center(cells[cells.size() / 2].x, cells[cells.size() / 2].y);
    h.view = {p.x(), p.y(), 0.3};
    return h;
  }();
  return house;
}

api::SensorSpec Size(const benchmark::State& s) {
  api::SensorSpec spec;
  spec.width = static_cast<int>(s.range(0));
  spec.height = static_cast<int>(s.range(1));
  return spec;
}

void BM_Render(benchmark::State& state) {
  const House& h = TheHouse();
  sim::RendererConfig c;
  c.sensor = Size(state);
  c.cull = state.range(2) != 0;
  auto r = sim::Renderer::Make(h.mesh, c);
  sim::Frame o;
  api::Pose p = h.view;
  double drawn = 0.0;
  for (auto _ : state) {
    p.yaw += 0.01;
    r->Render(p, &o);
    drawn += static_cast<double>(r->drawn_triangles());
    benchmark::DoNotOptimize(o.depth.data.data());
  }
  state.counters["triangles"] = static_cast<double>(r->triangles());
  state.counters["drawn"] = drawn / static_cast<double>(std::max<int64_t>(1, state.iterations()));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render)->Args({80, 60, 1})->Args({160, 120, 1})->Args({160, 120, 0})->Args({640, 480, 1})->Args({640, 480, 0})->UseRealTime()->Unit(benchmark::kMillisecond);

// What an episode pays before its first frame: a context, the program (and
// llvmpipe's JIT of its shaders at the first draw), the mesh upload.
void BM_RendererMakeAndFirstFrame(benchmark::State& state) {
  const House& h = TheHouse();
  sim::RendererConfig c;
  sim::Frame o;
  for (auto _ : state) {
    auto r = sim::Renderer::Make(h.mesh, c);
    r->Render(h.view, &o);
    benchmark::DoNotOptimize(o.depth.data.data());
  }
}
BENCHMARK(BM_RendererMakeAndFirstFrame)->UseRealTime()->Unit(benchmark::kMillisecond);

// An Env for an episode (renderer, physics world, detector) and its Reset.
void BM_EnvMakeAndReset(benchmark::State& state) {
  const House& h = TheHouse();
  sim::Episode e;
  e.id = "bench";
  e.start = h.view;
  for (auto _ : state) {
    sim::Env env(h.scene, sim::EnvConfig{});
    const api::Observation o = env.Reset(e);
    benchmark::DoNotOptimize(o.depth.data.data());
  }
}
BENCHMARK(BM_EnvMakeAndReset)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_BareDraw(benchmark::State& state) {
  const House& h = TheHouse();
  auto b = sim::BareDraw::Make(h.mesh, Size(state));
  api::Pose p = h.view;
  for (auto _ : state) {
    p.yaw += 0.01;
    b->Draw(p);
  }
  state.counters["triangles"] = static_cast<double>(b->triangles());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareDraw)->Args({160, 120})->Args({640, 480})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_EnvStep(benchmark::State& state) {
  const House& h = TheHouse();
  sim::EnvConfig c;  // 160x120
  c.max_steps = 1 << 30;
  sim::Env env(h.scene, c);
  sim::Episode e;
  e.id = "bench";
  e.start = h.view;
  env.Reset(e);
  const api::Action cycle[] = {api::Action::kMoveForward, api::Action::kMoveForward, api::Action::kTurnLeft,
                               api::Action::kMoveForward, api::Action::kTurnRight, api::Action::kMoveForward};
  size_t i = 0;
  for (auto _ : state) {
    const api::Observation o = env.Step(cycle[i++ % 6]);
    benchmark::DoNotOptimize(o.rgb.data.data());
    if (i % 60 == 0) env.Reset(e);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EnvStep)->UseRealTime()->Unit(benchmark::kMillisecond);

// N workers in one process, each with its own Env on the shared SceneModel:
// one iteration is 60 steps in every worker at once; wall time is measured.
void BM_EnvStepWorkers(benchmark::State& state) {
  const House& h = TheHouse();
  const int workers = static_cast<int>(state.range(0));
  sim::EnvConfig c;
  c.max_steps = 1 << 30;
  std::vector<std::unique_ptr<sim::Env>> envs;
  sim::Episode e;
  e.id = "bench";
  e.start = h.view;
  for (int w = 0; w < workers; ++w) envs.push_back(std::make_unique<sim::Env>(h.scene, c));
  const api::Action cycle[] = {api::Action::kMoveForward, api::Action::kMoveForward, api::Action::kTurnLeft,
                               api::Action::kMoveForward, api::Action::kTurnRight, api::Action::kMoveForward};
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) {
      threads.emplace_back([&, w] {
        envs[w]->Reset(e);
        for (int i = 0; i < 60; ++i) benchmark::DoNotOptimize(envs[w]->Step(cycle[i % 6]).rgb.data.data());
      });
    }
    for (auto& t : threads) t.join();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.SetItemsProcessed(state.iterations() * 60 * workers);
}
BENCHMARK(BM_EnvStepWorkers)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_PhysicsStep(benchmark::State& state) {
  const House& h = TheHouse();
  auto w = sim::RobotWorld::Make(h.mesh, h.layout);
  w->Reset(h.view);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(w->Act(i++ % 3 == 2 ? api::Action::kTurnLeft : api::Action::kMoveForward));
    if (i % 60 == 0) w->Reset(h.view);
  }
}
BENCHMARK(BM_PhysicsStep)->UseRealTime()->Unit(benchmark::kMillisecond);

// The view points of the house's chairs: the sources of a category's field.
std::vector<cv::Point> ChairViewPoints(const sim::NavGrid& nav) {
  std::vector<cv::Point> sources;
  for (int id : nav.Instances(api::ObjectCategory::kChair)) {
    const auto& v = nav.ViewPoints(id);
    sources.insert(sources.end(), v.begin(), v.end());
  }
  return sources;
}

void BM_GeodesicField(benchmark::State& state) {
  const sim::NavGrid& nav = TheHouse().scene->nav();
  const std::vector<cv::Point> sources = ChairViewPoints(nav);
  for (auto _ : state) {
    benchmark::DoNotOptimize(scenes::GeodesicDistances(nav.navigable(), sources, nav.spec().cell).data);
  }
  state.counters["cells"] = static_cast<double>(nav.navigable().total());
}
BENCHMARK(BM_GeodesicField)->Unit(benchmark::kMillisecond);

// The ground truth's field since issue 28: any-angle (Lazy Theta*) from the same view points.
void BM_AnyAngleField(benchmark::State& state) {
  const sim::NavGrid& nav = TheHouse().scene->nav();
  const std::vector<cv::Point> sources = ChairViewPoints(nav);
  for (auto _ : state) {
    benchmark::DoNotOptimize(api::AnyAngleDistances(nav.navigable(), sources, nav.spec().cell).data);
  }
  state.counters["cells"] = static_cast<double>(nav.navigable().total());
}
BENCHMARK(BM_AnyAngleField)->Unit(benchmark::kMillisecond);

void BM_NavGridBuild(benchmark::State& state) {
  const House& h = TheHouse();
  for (auto _ : state) benchmark::DoNotOptimize(sim::NavGrid::Build(h.layout, h.mesh));
}
BENCHMARK(BM_NavGridBuild)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
