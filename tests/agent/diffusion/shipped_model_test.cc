// The shipped floor-plan model: it loads, fits the grid, and inpaints held-out
// plans better than simple fills (procgen-val houses are generated here; the
// R2V val plans need ../shared/data and skip visibly without it).
#include <gtest/gtest.h>

#include <filesystem>

#include "agent/diffusion/training/evaluate.h"
#include "agent/diffusion/model.h"
#include "agent/diffusion/training/plan_data.h"
#include "tests/scenes/data_dir.h"

namespace zsn::agent::diffusion {
namespace {

namespace fs = std::filesystem;

[[maybe_unused]] const bool kOneThread = [] {
  SetDiffusionThreads(1);
  return true;
}();

const char* kDir = "agent/diffusion/models/floorplan";

std::shared_ptr<const DiffusionModel> Shipped() { return DiffusionModel::Load(kDir); }

TEST(ShippedDiffusionModel, LoadsAndFitsTheGrid) {
  // The plans-only model and the EAM's default, fine-tuned on its own maps.
  for (const std::string dir : {kDir, "agent/diffusion/models/floorplan-eam"}) {
    ASSERT_TRUE(fs::exists(dir + "/model.safetensors")) << "the shipped model is missing: " << dir;
    const std::shared_ptr<const DiffusionModel> m = DiffusionModel::Load(dir);
    EXPECT_EQ(m->config().size, kGridSize);
    EXPECT_DOUBLE_EQ(m->config().cell, kCellSize);
    EXPECT_EQ(m->config().classes, kNumClasses);
    EXPECT_TRUE(m->config().conditional);
    EXPECT_GT(m->parameters(), 100000);
    EXPECT_TRUE(fs::exists(dir + "/training_log.txt"));
  }
}

// Accuracy of [nearest-room fill, diffusion] on `plans`, one mask each (the
// sampler's defaults: one step of 16 samples).
std::pair<double, double> Score(const std::vector<PlanGrid>& plans, const Inpainter& other) {
  const std::unique_ptr<Inpainter> diffusion = MakeDiffusionInpainter(Shipped());
  EvalOptions o;
  o.masks_per_plan = 1;
  o.seed = 5;
  const EvalReport r = EvaluateInpainters(plans, {&other, diffusion.get()}, o);
  return {r.methods[0].accuracy, r.methods[1].accuracy};
}

TEST(ShippedDiffusionModel, BeatsTheNearestRoomFillOnProcgenVal) {
  const PlanSet set = RasterizeAll("procgen", GenerateRecipe("scenes/recipes/procgen-val.toml", 8));
  const std::unique_ptr<Inpainter> nearest = MakeNearestRoomFill();
  const auto [fill, diffusion] = Score(set.grids, *nearest);
  EXPECT_GT(diffusion, fill + 0.05) << "nearest room " << fill << ", diffusion " << diffusion;
}

TEST(ShippedDiffusionModel, FarAboveTheMajorityFillOnR2vVal) {
  const std::string plans = ::zsn::testing::SharedDataDir() + "/r2v-floorplans/plans";
  if (!fs::is_directory(plans)) GTEST_SKIP() << "no R2V plans at " << plans << " (set ZSN_DATA)";
  PlanSet set = RasterizeAll("r2v", ReadR2vSplit(plans, "val"));
  set.grids.resize(std::min<size_t>(set.grids.size(), 12));
  const std::unique_ptr<Inpainter> majority = MakeMajorityFill(CountPriors(set.grids));
  const auto [fill, diffusion] = Score(set.grids, *majority);
  EXPECT_GT(diffusion, fill + 0.1) << "majority " << fill << ", diffusion " << diffusion;
}

// The plans-only model under the EAM's sampler, one step of 4 samples (the
// class probabilities at the noisiest level, each cell's marginal), against
// the 5 steps x 4 samples the EAM had before (each sample committed to one
// plan, the mean of 4 plans): righter at a fifth of the network calls, and
// above nearest room's 47.5% on R2V val (docs/diffusion.md, "One step").
double Accuracy(const std::vector<PlanGrid>& plans, int steps) {
  SamplerOptions s;
  s.steps = steps;
  s.samples = 4;
  const std::unique_ptr<Inpainter> inpainter = MakeDiffusionInpainter(Shipped(), s);
  EvalOptions o;
  o.masks_per_plan = 1;
  o.seed = 5;
  return EvaluateInpainters(plans, {inpainter.get()}, o).methods[0].accuracy;
}

TEST(ShippedDiffusionModel, OneStepIsRighterThanFiveStepsOnR2vVal) {
  const std::string plans = ::zsn::testing::SharedDataDir() + "/r2v-floorplans/plans";
  if (!fs::is_directory(plans)) GTEST_SKIP() << "no R2V plans at " << plans << " (set ZSN_DATA)";
  PlanSet set = RasterizeAll("r2v", ReadR2vSplit(plans, "val"));
  set.grids.resize(std::min<size_t>(set.grids.size(), 24));
  const double one = Accuracy(set.grids, 1), five = Accuracy(set.grids, 5);
  EXPECT_GT(one, 0.5) << "1 step " << one;
  EXPECT_GT(one, five + 0.05) << "1 step " << one << ", 5 steps " << five;
}

}  // namespace
}  // namespace zsn::agent::diffusion
