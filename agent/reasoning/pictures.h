// The pictures an MLLM backend gets (the paper's PaintEAMPic and
// PaintObjPic), drawn with OpenCV from the agent's own beliefs only:
//   EAM picture     the room-type layer (observed cells in their type's
//                   colour, predicted cells paler, seen cells without a type
//                   grey, obstacles dark, unknown black), the frontiers as
//                   numbered yellow circles, the robot as a white arrow, and
//                   a legend of the room types shown;
//   object picture  the same map dimmed, the candidate objects as numbered
//                   circles with their names.
// Deterministic (same beliefs, same bytes), so a picture's bytes can key a
// response cache.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "agent/api/room_type_map.h"
#include "agent/reasoning/reasoner.h"
#include "sim/api/types.h"

namespace zsn::agent::reasoning {

struct PictureOptions {
  int pixels_per_cell = 4;  // 0.2 m cells: 20 px a metre
  int margin_cells = 5;     // around the observed part
};

cv::Mat PaintEamPicture(const RoomTypeMap& map, const std::vector<Candidate>& frontiers, const api::Pose& robot,
                        const PictureOptions& options = {});
cv::Mat PaintObjectPicture(const RoomTypeMap& map, const std::vector<Candidate>& objects, const api::Pose& robot,
                           const PictureOptions& options = {});

// PNG bytes of a BGR picture.
std::vector<unsigned char> EncodePng(const cv::Mat& bgr);

}  // namespace zsn::agent::reasoning
