// What an agent sees and does: the sensor spec, the robot pose, the discrete
// actions and the observation. Fixed conventions (DESIGN.md): move_forward
// 0.25 m, turns 30 degrees, camera 0.88 m high, HFOV 79 degrees, depth 0.5-5 m,
// 640x480 (Habitat) and 160x120 (fast) presets.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/taxonomy.h"

namespace zsn::api {

// Planar pose: x, y in metres on the floor, yaw about +z from +x (radians).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

enum class Action { kStop = 0, kMoveForward, kTurnLeft, kTurnRight };
std::string_view ActionName(Action a);             // "stop", "move_forward", ...
std::optional<Action> ActionFromName(std::string_view name);
// One letter each: S, F, L, R (for `zsonbench drive --actions FFLFR`).
std::optional<Action> ActionFromLetter(char c);

struct SensorSpec {
  int width = 160;
  int height = 120;
  double hfov_deg = 79.0;
  double camera_height = 0.88;
  double min_depth = 0.5;
  double max_depth = 5.0;
  static SensorSpec Habitat() { return {640, 480}; }
  static SensorSpec Fast() { return {160, 120}; }
  // Focal length in pixels along x (square pixels).
  double focal() const;
  bool operator==(const SensorSpec& o) const {
    return width == o.width && height == o.height && hfov_deg == o.hfov_deg && camera_height == o.camera_height &&
           min_depth == o.min_depth && max_depth == o.max_depth;
  }
};

// An image stored row-major, row 0 at the top.
template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;
  T& at(int row, int col, int c = 0) { return data[(static_cast<size_t>(row) * width + col) * channels + c]; }
  const T& at(int row, int col, int c = 0) const {
    return data[(static_cast<size_t>(row) * width + col) * channels + c];
  }
};

// One object the simulator's detector reports in a frame (the noisy
// semantic sensor, sim/perception): what an agent knows of objects. Never the
// scene's label map.
struct Detection {
  ObjectCategory category = ObjectCategory::kChair;
  float score = 1.0f;
  std::vector<int> pixels;               // row * width + col
  int min_row = 0, min_col = 0, max_row = 0, max_col = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // plan frame, the median of the mask's points
  double distance = 0.0;                 // median depth of the mask, m
};

// The plan-frame point seen at pixel (row, col) with depth z (metres along the axis).
Eigen::Vector3d BackProject(const Pose& pose, const SensorSpec& sensor, int row, int col, double z);

// BackProject for the pixels of one frame: the focal length and the
// heading's cosine and sine worked out once; the same arithmetic, so the same
// points to the bit.
class BackProjector {
 public:
  BackProjector(const Pose& pose, const SensorSpec& sensor);
  Eigen::Vector3d operator()(int row, int col, double z) const {
    const double right = (col + 0.5 - half_width_) / f_ * z;
    const double up = -(row + 0.5 - half_height_) / f_ * z;
    // forward (c, sn), right (sn, -c)
    return {x_ + c_ * z + sn_ * right, y_ + sn_ * z - c_ * right, camera_height_ + up};
  }

 private:
  double f_, half_width_, half_height_, c_, sn_, x_, y_, camera_height_;
};

struct Observation {
  Image<uint8_t> rgb;        // 3 channels
  // Metres along the optical axis, clamped to [min_depth, max_depth] as
  // Habitat's depth sensor does: a reading of min_depth means "a surface at
  // min_depth or nearer" (too near to tell), one of max_depth "nothing nearer
  // than max_depth" (too far, or nothing at all). Neither is a surface at
  // that distance.
  Image<float> depth;
  Pose pose;                 // noiseless GPS + compass
  int step = 0;
  bool collided = false;     // the last action met an obstacle
  std::vector<Detection> detections;  // the detector's, this frame (empty when the Env runs none)
};

}  // namespace zsn::api
