#include "benchmark/metrics/room_map_metrics.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/taxonomy.h"

namespace zsn::bench {

RoomMapScore ScoreRoomMap(const agent::RoomTypeMap& map, const RoomTruth& truth,
                          std::vector<std::vector<int>>* confusion) {
  if (confusion) confusion->resize(api::kNumRoomTypes, std::vector<int>(api::kNumRoomTypes + 1, 0));
  if (map.type.size() != map.size() || map.observed.size() != map.size() || map.predicted.size() != map.size()) {
    throw Error("ScoreRoomMap: the room map's layers do not match its size");
  }
  if (truth.room_type.type() != CV_32S) throw Error("ScoreRoomMap: the truth raster must be CV_32S");
  const int living = static_cast<int>(api::RoomType::kLivingRoom);
  RoomMapScore s;
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      const size_t i = static_cast<size_t>(r) * map.cols + c;
      if (!map.observed[i] && !map.predicted[i]) continue;
      const Eigen::Vector2d p = map.Center(r, c);
      const int tc = static_cast<int>(std::floor((p.x() - truth.origin.x()) / truth.cell));
      const int tr = static_cast<int>(std::floor((p.y() - truth.origin.y()) / truth.cell));
      if (tr < 0 || tc < 0 || tr >= truth.room_type.rows || tc >= truth.room_type.cols) continue;
      const int gt = truth.room_type.at<int32_t>(tr, tc);
      if (gt < 0) continue;
      const bool right = map.type[i] == gt;
      if (map.observed[i]) {
        ++s.observed;
        s.observed_correct += right;
        s.observed_untyped += map.type[i] < 0;
        if (confusion && gt < api::kNumRoomTypes) ++(*confusion)[gt][map.type[i] + 1];
        if (gt != living) {
          ++s.observed_no_living;
          s.observed_correct_no_living += right;
        }
      } else {
        ++s.predicted;
        s.predicted_correct += right;
      }
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.suc = s.observed > 0 ? static_cast<double>(s.observed_correct) / s.observed : nan;
  s.epp = s.observed > 0 ? static_cast<double>(s.predicted_correct) / s.observed : nan;
  s.suc_no_living = s.observed_no_living > 0 ? static_cast<double>(s.observed_correct_no_living) / s.observed_no_living : nan;
  s.predicted_precision = s.predicted > 0 ? static_cast<double>(s.predicted_correct) / s.predicted : nan;
  return s;
}

}  // namespace zsn::bench
