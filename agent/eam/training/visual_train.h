// Training the visual room classifier (agent/eam/visual_room.h), the
// GLIP-EAM ablation's frame classifier: frames rendered at random navigable
// poses in a data set's houses, each labelled with the ground-truth room under
// most of its visible floor, and a seeded training loop (AdamW, cross-entropy,
// horizontal flips). Used by `zsonbench train visual-room`; never linked by an
// agent (it reads scenes and their ground truth).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/eam/visual_room.h"

namespace zsn::agent::eam {

struct VisualSample {
  std::vector<float> input;  // VisualRoomClassifier::Prepare's layout
  int room = 0;              // api::RoomType
  std::string house;
};

struct VisualFrameOptions {
  int frames_per_house = 40;
  uint64_t seed = 0;
  double min_share = 0.6;    // of the frame's floor points in one room, else the frame is skipped
  int min_floor_points = 40; // floor points (of the pixels sampled every 2 rows and columns) at least
  VisualRoomConfig net;
};

using Log = std::function<void(const std::string&)>;

// The first `houses` scenes (*.scene.json, in name order; 0 = all) of a
// data set folder. Seeded: the same arguments give the same frames.
std::vector<VisualSample> RenderRoomFrames(const std::string& dataset_folder, int houses, const VisualFrameOptions& options,
                                           const Log& log = nullptr);

// Splits `samples` by house: those of the last `held_out` houses (in name
// order) go to `held`, the rest stay. The training houses' own split for
// choosing the epoch, so that no validation house chooses it. Throws when
// `held_out` is negative or leaves no house to train on.
void HoldOutHouses(std::vector<VisualSample>& samples, int held_out, std::vector<VisualSample>* held);

struct VisualTrainOptions {
  int epochs = 12;
  int batch = 32;
  double lr = 2e-3;
  double weight_decay = 1e-4;
  uint64_t seed = 0;
};

struct VisualTrainReport {
  double train_top1 = 0.0, val_top1 = 0.0;  // val: of the frames that chose the epoch
  int best_epoch = 0;
};

// Trains from scratch; keeps the weights of the epoch with the best
// validation top-1 (no validation: the last).
std::shared_ptr<VisualRoomClassifier> TrainVisualRoom(const std::vector<VisualSample>& train,
                                                      const std::vector<VisualSample>& val, const VisualRoomConfig& config,
                                                      const VisualTrainOptions& options, const Log& log = nullptr,
                                                      VisualTrainReport* report = nullptr);

// Top-1 accuracy, and the confusion [true][predicted] when asked.
double VisualTop1(const VisualRoomClassifier& model, const std::vector<VisualSample>& samples,
                  std::vector<std::vector<int>>* confusion = nullptr);

}  // namespace zsn::agent::eam
