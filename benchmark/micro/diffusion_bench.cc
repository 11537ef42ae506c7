// Floor-plan inpainting speed: one RePaint inpainting of the full 64 x 64 grid
// at the shipped sampler settings (2 threads; the budget is 1 s), the
// U-Net's forward pass, and the simple fills. Uses the shipped model when it is
// there (agent/diffusion/models/floorplan), else an untrained one of the same
// size (same cost).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "agent/diffusion/inpainter.h"
#include "agent/diffusion/model.h"
#include "agent/diffusion/observation.h"
#include "agent/diffusion/training/rasterize.h"
#include "scenes/procgen/house_generator.h"

namespace {

using namespace zsn::agent::diffusion;

std::shared_ptr<const DiffusionModel> Model() {
  static std::shared_ptr<const DiffusionModel> m = [] {
    const std::string dir = "agent/diffusion/models/floorplan";
    if (std::filesystem::exists(dir + "/model.safetensors")) return std::shared_ptr<const DiffusionModel>(DiffusionModel::Load(dir));
    return std::shared_ptr<const DiffusionModel>(DiffusionModel::Create(ModelConfig{}, 0));
  }();
  return m;
}

const Observation& Case() {
  static const Observation o = [] {
    const PlanGrid truth = Rasterize(zsn::scenes::GenerateHouse(200000));
    return Explore(truth, 0.4, 1);
  }();
  return o;
}

// Two libtorch threads for the whole run, set before any torch work (set again
// between benchmarks, libtorch's pool did not use the second thread).
[[maybe_unused]] const bool kTwoThreads = [] {
  SetDiffusionThreads(2);
  return true;
}();

void BM_DiffusionInpaint(benchmark::State& state) {
  SamplerOptions s;
  s.steps = static_cast<int>(state.range(1));
  s.samples = static_cast<int>(state.range(2));
  s.resample = static_cast<int>(state.range(3));
  const std::unique_ptr<Inpainter> inpainter = MakeDiffusionInpainter(Model(), s);
  for (auto _ : state) benchmark::DoNotOptimize(inpainter->Inpaint(Case().known));
  state.SetLabel(std::to_string(s.steps) + " steps x " + std::to_string(s.resample) + " passes, " +
                 std::to_string(s.samples) + " samples");
}
// (unused), steps, samples, resample; the first rows are eval inpaint's and the EAM's settings.
BENCHMARK(BM_DiffusionInpaint)->Args({2, 1, 16, 1})->Args({2, 1, 4, 1})->Args({2, 10, 16, 1})->Args({2, 10, 8, 2})->Args({2, 10, 4, 2})
    ->Args({2, 20, 16, 1})->Args({2, 5, 16, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

// One U-Net forward pass on a batch of 4 plans: patch, base channels, levels.
void BM_UNetForward(benchmark::State& state) {
  ModelConfig c;
  c.patch = static_cast<int>(state.range(0));
  c.base_channels = static_cast<int>(state.range(1));
  c.mults = state.range(2) == 3 ? std::vector<int>{1, 2, 2} : std::vector<int>{1, 2, 4, 4};
  std::shared_ptr<const DiffusionModel> m = DiffusionModel::Create(c, 0);
  const std::unique_ptr<Inpainter> one = MakeDiffusionInpainter(std::move(m), SamplerOptions{1, 1, 4, 0, true});
  for (auto _ : state) benchmark::DoNotOptimize(one->Inpaint(Case().known));
}
BENCHMARK(BM_UNetForward)->Args({2, 32, 3})->Args({2, 24, 3})->Args({1, 16, 4})->Args({2, 48, 3})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_NearestRoomFill(benchmark::State& state) {
  const std::unique_ptr<Inpainter> fill = MakeNearestRoomFill();
  for (auto _ : state) benchmark::DoNotOptimize(fill->Inpaint(Case().known));
}
BENCHMARK(BM_NearestRoomFill)->Unit(benchmark::kMillisecond);

void BM_Explore(benchmark::State& state) {
  const PlanGrid truth = Rasterize(zsn::scenes::GenerateHouse(200000));
  uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(Explore(truth, 0.4, ++seed));
}
BENCHMARK(BM_Explore)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
