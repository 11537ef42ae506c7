// Internal: the visual room classifier's libtorch network, shared by
// visual_room.cc and training/visual_train.cc (nothing else includes torch).
#pragma once

#include <torch/torch.h>

#include "agent/eam/visual_room.h"
#include "core/taxonomy.h"

namespace zsn::agent::eam {

struct VisualNetImpl : torch::nn::Module {
  explicit VisualNetImpl(const VisualRoomConfig& c)
      : c1(torch::nn::Conv2dOptions(3, c.channels, 3).padding(1)),
        c2(torch::nn::Conv2dOptions(c.channels, 2 * c.channels, 3).padding(1)),
        c3(torch::nn::Conv2dOptions(2 * c.channels, 4 * c.channels, 3).padding(1)),
        c4(torch::nn::Conv2dOptions(4 * c.channels, 4 * c.channels, 3).padding(1)),
        head(4 * c.channels, api::kNumRoomTypes) {
    register_module("c1", c1);
    register_module("c2", c2);
    register_module("c3", c3);
    register_module("c4", c4);
    register_module("head", head);
  }
  // (N, 3, H, W) in [0, 1] -> (N, rooms) logits.
  torch::Tensor forward(torch::Tensor x) {
    x = torch::max_pool2d(torch::relu(c1(x)), 2);
    x = torch::max_pool2d(torch::relu(c2(x)), 2);
    x = torch::max_pool2d(torch::relu(c3(x)), 2);
    x = torch::relu(c4(x));
    x = x.mean({2, 3});
    return head(x);
  }
  torch::nn::Conv2d c1, c2, c3, c4;
  torch::nn::Linear head;
};
TORCH_MODULE(VisualNet);

struct VisualRoomClassifier::Impl {
  VisualRoomConfig config;
  VisualNet net{nullptr};
};

}  // namespace zsn::agent::eam
