// The floor-plan diffusion model: a small U-Net denoising diffusion model in
// pixel space over the class grid (one-hot classes scaled to {-1, +1}), cosine
// noise schedule, x0-parameterised (the network gives class logits for the
// clean plan; trained with cross-entropy), sampled with DDIM's strided
// deterministic update. It plays the part of the paper's Stable Diffusion 1.5 +
// LoRA; anything behind the Inpainter interface can replace it. libtorch stays
// in model.cc / train.cc.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agent/diffusion/inpainter.h"
#include "agent/diffusion/plan_grid.h"

namespace zsn::agent::diffusion {

struct ModelConfig {
  int size = kGridSize;
  int classes = kNumClasses;
  double cell = kCellSize;
  int patch = 2;                       // cells per side folded into channels before the U-Net (space to depth)
  int base_channels = 32;              // channels at the first level
  std::vector<int> mults = {1, 2, 2};  // per level; each level after the first halves the grid
  int timesteps = 1000;                // training noise levels
  // The U-Net also sees the observation (observed classes one-hot, zero where
  // unknown, and the mask), as Stable Diffusion's inpainting U-Net does; trained
  // with exploration masks and, a fifth of the time, nothing observed.
  bool conditional = true;
};

struct SamplerOptions {
  // DDIM steps (strided over the training noise levels). One step is the
  // network's class probabilities at the noisiest level: its estimate of each
  // cell's marginal given the observation, which is what the EAM and EPP read
  // (docs/diffusion.md, "One step"); more steps commit each sample to one plan.
  int steps = 1;
  int resample = 1;   // RePaint: passes over each step (1 = no resampling jump)
  int samples = 16;   // plans sampled in one batch and averaged
  uint64_t seed = 0;
  bool condition = true;  // feed the observation to a conditional model (false: RePaint replacement only)
  // RePaint's replacement of the observed cells by their noised observation at
  // every step (false: the conditional U-Net alone decides them too, as for an
  // observation it was trained to doubt: the EAM's own maps).
  bool replace_known = true;
};

class DiffusionModel {
 public:
  struct Impl;
  static std::unique_ptr<DiffusionModel> Create(const ModelConfig& config, uint64_t seed);
  // A directory with config.json and model.safetensors; missing or mismatched
  // tensors and bad configs throw errors naming them.
  static std::unique_ptr<DiffusionModel> Load(const std::string& dir);
  void Save(const std::string& dir, const std::map<std::string, std::string>& metadata = {}) const;
  ~DiffusionModel();

  const ModelConfig& config() const;
  int64_t parameters() const;
  Impl& impl() const { return *impl_; }

 private:
  explicit DiffusionModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// RePaint inpainting (Lugmayr et al. 2022) with the DDIM sampler: at every
// reverse step the observed cells are replaced by their observation noised to
// that level, x_{t-1} = m * x_known + (1 - m) * x_unknown, and each step is
// redone `resample` times after re-noising one step up. Known cells are the
// observed room types and walls (doors and outside count too where observed).
// The prediction averages the samples' final class probabilities over room
// types; the confidence is the averaged probability of the chosen type.
std::unique_ptr<Inpainter> MakeDiffusionInpainter(std::shared_ptr<const DiffusionModel> model,
                                                  const SamplerOptions& options = {});

// The same with the observation fed to the U-Net turned off: RePaint alone.
std::unique_ptr<Inpainter> MakeRepaintOnlyInpainter(std::shared_ptr<const DiffusionModel> model,
                                                    const SamplerOptions& options = {});

// Unconditional samples (nothing observed), most likely class per cell. A
// plausible plan needs several steps (10): one step gives each cell's
// marginal, whose argmax is no plan.
std::vector<PlanGrid> SamplePlans(const DiffusionModel& model, const SamplerOptions& options);

// Torch threads for the sampler and training.
void SetDiffusionThreads(int threads);

}  // namespace zsn::agent::diffusion
