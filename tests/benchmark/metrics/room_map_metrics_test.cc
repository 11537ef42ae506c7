#include "benchmark/metrics/room_map_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/taxonomy.h"

namespace zsn::bench {
namespace {

constexpr int kBed = static_cast<int>(api::RoomType::kBedroom);
constexpr int kKitchen = static_cast<int>(api::RoomType::kKitchen);
constexpr int kLiving = static_cast<int>(api::RoomType::kLivingRoom);

// Truth: 4 x 4 cells of 0.5 m from (0, 0); columns 0-1 bedroom, column 2
// kitchen, column 3 outside every room.
RoomTruth Truth() {
  RoomTruth t;
  t.cell = 0.5;
  t.room_type = cv::Mat(4, 4, CV_32S, cv::Scalar(-1));
  t.room_type.colRange(0, 2).setTo(kBed);
  t.room_type.col(2).setTo(kKitchen);
  return t;
}

// The agent's map on the same cells.
agent::RoomTypeMap Map() {
  agent::RoomTypeMap m;
  m.rows = m.cols = 4;
  m.cell = 0.5;
  m.type.assign(16, -1);
  m.observed.assign(16, 0);
  m.predicted.assign(16, 0);
  m.confidence.assign(16, 0.0f);
  return m;
}

TEST(ScoreRoomMap, SucOverObservedRoomCellsEppOverThemToo) {
  agent::RoomTypeMap m = Map();
  // Row 0 observed: bedroom right, bedroom right, kitchen cell called bedroom, outside cell (excluded).
  for (int c = 0; c < 4; ++c) m.observed[c] = 1, m.type[c] = kBed;
  // Row 1 observed without a type in column 0 (a disagreement), right in column 2.
  m.observed[4] = 1;
  m.observed[6] = 1, m.type[6] = kKitchen;
  // Rows 2-3 predicted: two right (bedroom, kitchen), one wrong, one outside (excluded).
  m.predicted[8] = 1, m.type[8] = kBed;
  m.predicted[10] = 1, m.type[10] = kKitchen;
  m.predicted[13] = 1, m.type[13] = kKitchen;
  m.predicted[15] = 1, m.type[15] = kBed;
  const RoomMapScore s = ScoreRoomMap(m, Truth());
  EXPECT_EQ(s.observed, 5);
  EXPECT_EQ(s.observed_correct, 3);
  EXPECT_EQ(s.observed_untyped, 1);
  EXPECT_NEAR(s.suc, 3.0 / 5.0, 1e-12);
  EXPECT_EQ(s.predicted, 3);
  EXPECT_EQ(s.predicted_correct, 2);
  EXPECT_NEAR(s.epp, 2.0 / 5.0, 1e-12);  // correct predicted area over observed area
  EXPECT_NEAR(s.predicted_precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(s.suc_no_living, s.suc, 1e-12);  // no living room here
}

TEST(ScoreRoomMap, LivingRoomsCanBeLeftOutAndEmptyMapsAreUndefined) {
  RoomTruth t = Truth();
  t.room_type.col(1).setTo(kLiving);
  agent::RoomTypeMap m = Map();
  for (int r = 0; r < 4; ++r) {
    m.observed[r * 4 + 0] = 1, m.type[r * 4 + 0] = kKitchen;  // bedroom cells called kitchen: wrong
    m.observed[r * 4 + 1] = 1, m.type[r * 4 + 1] = kLiving;   // living room: right
  }
  const RoomMapScore s = ScoreRoomMap(m, t);
  EXPECT_NEAR(s.suc, 0.5, 1e-12);
  EXPECT_NEAR(s.suc_no_living, 0.0, 1e-12);
  const RoomMapScore none = ScoreRoomMap(Map(), t);
  EXPECT_TRUE(std::isnan(none.suc));
  EXPECT_TRUE(std::isnan(none.epp));
  EXPECT_TRUE(std::isnan(none.predicted_precision));
}

TEST(ScoreRoomMap, CellsOfAnotherSizeTakeTheTruthAtTheirCentre) {
  // 8 x 8 cells of 0.25 m offset by (0.1, 0): each reads the 0.5 m truth cell under its centre.
  agent::RoomTypeMap m;
  m.rows = m.cols = 8;
  m.cell = 0.25;
  m.origin = Eigen::Vector2d(0.1, 0.0);
  m.type.assign(64, kBed);
  m.observed.assign(64, 1);
  m.predicted.assign(64, 0);
  m.confidence.assign(64, 1.0f);
  std::vector<std::vector<int>> confusion;
  const RoomMapScore s = ScoreRoomMap(m, Truth(), &confusion);
  // Centres x = 0.225, 0.475, ..., 1.975: columns 0-3 (x < 1) bedroom, 4-5 kitchen (x < 1.5), 6-7 outside.
  EXPECT_EQ(s.observed, 8 * 6);
  EXPECT_EQ(s.observed_correct, 8 * 4);
  EXPECT_EQ(confusion[kKitchen][kBed + 1], 8 * 2);
  EXPECT_EQ(confusion[kBed][kBed + 1], 8 * 4);
  // Layers of the wrong size are an error.
  m.type.pop_back();
  EXPECT_THROW(ScoreRoomMap(m, Truth()), Error);
}

}  // namespace
}  // namespace zsn::bench
