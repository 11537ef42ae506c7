// The paper's GLIP-EAM ablation: a room classifier on the whole RGB frame
// (not on the detected objects), so a view across two rooms is one answer.
// No detector weights exist here, so it is a small CNN trained here
// (`zsonbench train visual-room`, agent/eam/training) on frames rendered in
// procgen-train and r2v-train houses, labelled with the ground-truth room
// under most of the visible floor. Input: the frame area-resized to
// width x height, RGB / 255; four 3x3 conv + ReLU layers (the first three
// followed by 2x2 max pooling), global average pooling, one linear layer to
// the room types; softmax. libtorch stays in visual_room.cc / training/.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agent/eam/room_classifier.h"
#include "sim/api/types.h"

namespace zsn::agent::eam {

struct VisualRoomConfig {
  int width = 80, height = 60;  // the network's input
  int channels = 24;            // of the first layer (then 2x, 4x, 4x)
};

class VisualRoomClassifier {
 public:
  struct Impl;
  static std::shared_ptr<VisualRoomClassifier> Create(const VisualRoomConfig& config, uint64_t seed);
  // config.json + model.safetensors; errors name the file and the tensor.
  static std::shared_ptr<VisualRoomClassifier> Load(const std::string& dir);
  void Save(const std::string& dir, const std::map<std::string, std::string>& metadata = {}) const;
  ~VisualRoomClassifier();

  // P(room type) for one frame (api::AllRoomTypes order).
  std::vector<double> Classify(const api::Image<uint8_t>& rgb) const;
  const VisualRoomConfig& config() const;
  int64_t parameters() const;
  Impl& impl() const { return *impl_; }

  // The network's input for a frame: 3 x height x width floats (channel-major), area-resized.
  static std::vector<float> Prepare(const api::Image<uint8_t>& rgb, const VisualRoomConfig& config);

 private:
  explicit VisualRoomClassifier(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The network as the EAM's room classifier (reads the pixels; "visual").
std::shared_ptr<const RoomClassifier> AsRoomClassifier(std::shared_ptr<const VisualRoomClassifier> net);

}  // namespace zsn::agent::eam
