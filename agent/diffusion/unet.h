// Internal: the U-Net and the noise schedule (included by model.cc and
// train.cc only: it pulls in libtorch).
#pragma once

#include <torch/torch.h>

#include "agent/diffusion/model.h"

namespace zsn::agent::diffusion {

struct ResBlockImpl : torch::nn::Module {
  ResBlockImpl(int in, int out, int temb);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& temb);
  torch::nn::GroupNorm norm1{nullptr}, norm2{nullptr};
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, skip{nullptr};
  torch::nn::Linear time{nullptr};
};
TORCH_MODULE(ResBlock);

struct UNetImpl : torch::nn::Module {
  explicit UNetImpl(const ModelConfig& c);
  // x: (B, classes, H, W) noisy plan; t: (B) noise levels in [0, timesteps);
  // cond: (B, classes + 1, H, W) observation (see Condition), used when the
  // config is conditional. Returns class logits of the clean plan, (B, classes, H, W).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& t, const torch::Tensor& cond);
  ModelConfig config;
  int temb_dim = 0;
  torch::nn::Linear time1{nullptr}, time2{nullptr};
  torch::nn::Conv2d in{nullptr}, out{nullptr};
  torch::nn::GroupNorm out_norm{nullptr};
  torch::nn::ModuleList down_blocks, downsamples, up_blocks, upsamples;
  ResBlock mid1{nullptr}, mid2{nullptr};
};
TORCH_MODULE(UNet);

// Cosine schedule (Nichol & Dhariwal 2021): alpha_bar for t in [0, T], with
// alpha_bar(0) close to 1 and alpha_bar(T) = 0 clipped to 1e-4.
double AlphaBar(double t, int timesteps);

// One-hot classes scaled to {-1, +1}: (B, classes, H, W) from B grids.
torch::Tensor EncodePlans(const std::vector<const PlanGrid*>& grids, int classes);

// The conditioning input: known (B, C, H, W) in {-1, +1} times mask (B, 1, H, W),
// then the mask. Undefined tensors give zeros (nothing observed).
torch::Tensor Condition(const torch::Tensor& known, const torch::Tensor& mask, int64_t batch, int classes, int size);

struct DiffusionModel::Impl {
  UNet net{nullptr};
};

}  // namespace zsn::agent::diffusion
