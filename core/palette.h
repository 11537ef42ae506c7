// One strong colour per room type (BGR, the tab20 tones), shared by every
// picture of an agent's room-type map: `zsonbench show --eam` and the EAM
// picture sent to an MLLM (agent/reasoning/pictures.h).
#pragma once

#include <opencv2/core.hpp>

#include "core/taxonomy.h"

namespace zsn::api {

inline cv::Scalar RoomTypeColour(int type) {
  static const cv::Scalar palette[] = {
      {180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}, {189, 103, 148}, {75, 86, 140},
      {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}, {232, 199, 174}, {120, 187, 255},
      {138, 223, 152}, {150, 152, 255}, {213, 176, 197}};
  static_assert(sizeof(palette) / sizeof(palette[0]) == kNumRoomTypes, "one colour per room type");
  return palette[((type % kNumRoomTypes) + kNumRoomTypes) % kNumRoomTypes];
}

}  // namespace zsn::api
