#include "benchmark/harness/eam_protocol.h"

#include <gtest/gtest.h>

#include <cmath>

#include "agent/sbert/classifier.h"
#include "core/error.h"
#include "core/taxonomy.h"
#include "tests/agent/diffusion/test_plans.h"

namespace zsn::bench {
namespace {

namespace diffusion = agent::diffusion;
using api::RoomType;
constexpr int kBedroom = static_cast<int>(RoomType::kBedroom);
constexpr int kKitchen = static_cast<int>(RoomType::kKitchen);
constexpr int kOffice = static_cast<int>(RoomType::kOffice);

// The two-room plan (bedroom x 0-4 m, kitchen x 4-8 m, y 0-3 m) on 0.2 m
// cells from (-1, -1): the truth raster and an empty agent map on the same grid.
constexpr int kRows = 25, kCols = 50;
RoomTruth Truth() {
  RoomTruth t;
  t.origin = Eigen::Vector2d(-1, -1);
  t.cell = 0.2;
  t.room_type = cv::Mat(kRows, kCols, CV_32S, cv::Scalar(-1));
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const double x = -1 + (c + 0.5) * 0.2, y = -1 + (r + 0.5) * 0.2;
      if (y > 0.05 && y < 2.95 && x > 0.05 && x < 3.95) t.room_type.at<int32_t>(r, c) = kBedroom;
      if (y > 0.05 && y < 2.95 && x > 4.05 && x < 7.95) t.room_type.at<int32_t>(r, c) = kKitchen;
    }
  }
  return t;
}

agent::RoomTypeMap EmptyMap() {
  agent::RoomTypeMap m;
  m.rows = kRows;
  m.cols = kCols;
  m.origin = Eigen::Vector2d(-1, -1);
  m.cell = 0.2;
  m.type.assign(m.size(), -1);
  m.observed.assign(m.size(), 0);
  m.predicted.assign(m.size(), 0);
  m.confidence.assign(m.size(), 0.0f);
  m.obstacle.assign(m.size(), 0);
  return m;
}

// The bedroom seen, and believed an office.
agent::RoomTypeMap BedroomSeenAsOffice() {
  agent::RoomTypeMap m = EmptyMap();
  const RoomTruth t = Truth();
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      if (t.room_type.at<int32_t>(r, c) != kBedroom) continue;
      m.observed[static_cast<size_t>(r) * kCols + c] = 1;
      m.type[static_cast<size_t>(r) * kCols + c] = static_cast<int8_t>(kOffice);
    }
  }
  return m;
}

// Answers kitchen on every unknown cell with a floor probability of 0.6, and keeps the grid it was given.
class KitchenEverywhere final : public diffusion::Inpainter {
 public:
  std::string name() const override { return "kitchen"; }
  diffusion::RoomPrediction Inpaint(const diffusion::PlanGrid& observed) const override {
    last = observed;
    std::array<double, diffusion::kNumRooms> fill{};
    fill[kKitchen] = 1.0;
    diffusion::RoomPrediction p = diffusion::StartPrediction(observed, fill);
    p.floor.assign(observed.cells.size(), 0.6f);
    if (confidence >= 0.0f) {
      for (size_t j = 0; j < p.confidence.size(); ++j) {
        if (observed.cells[j] == diffusion::kUnknown) p.confidence[j] = confidence;
      }
    }
    return p;
  }
  float confidence = -1.0f;  // >= 0: every unknown cell's type confidence
  mutable diffusion::PlanGrid last;
};

TEST(EamProtocol, ThePerfectPredictorGetsEveryUnseenRoomCell) {
  const RoomTruth t = Truth();
  const agent::RoomTypeMap m = BedroomSeenAsOffice();
  // Bedroom 20 x 15 cells seen (centres x 0.1-3.9 m, y 0.1-2.9 m), kitchen 20 x 15 unseen.
  EXPECT_NEAR(PerfectEpp(m, t), 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(PerfectEpp(EmptyMap(), t)));
}

TEST(EamProtocol, OfflineTheInpainterIsGivenTheTruePlanOnTheSeenCells) {
  const scenes::Layout layout = diffusion::testing::TwoRooms();
  const agent::RoomTypeMap m = BedroomSeenAsOffice();
  KitchenEverywhere inpainter;
  const agent::RoomTypeMap off = OfflinePrediction(m, Eigen::Vector2d(2, 1.5), layout, inpainter, 0.5);
  // What it was shown: the bedroom as a bedroom (not the agent's office), nothing of the kitchen.
  const diffusion::PlanGrid& g = inpainter.last;
  int bedroom = 0, office = 0, kitchen = 0, walls = 0;
  for (uint8_t v : g.cells) bedroom += v == kBedroom, office += v == kOffice, kitchen += v == kKitchen, walls += v == diffusion::kWall;
  EXPECT_GT(bedroom, 120);  // about 15 x 11 model cells
  EXPECT_EQ(office, 0);
  EXPECT_EQ(kitchen, 0);
  // The unseen cells take the answer (floor 0.6 >= 0.5); the seen ones stay the agent's.
  const RoomMapScore s = ScoreRoomMap(off, Truth());
  EXPECT_EQ(s.predicted, 20 * 15);  // every unseen kitchen cell is inside the 16 m window
  EXPECT_EQ(s.predicted_correct, 20 * 15);
  EXPECT_EQ(s.observed_correct, 0);  // still the office
  EXPECT_NEAR(s.epp, 1.0, 1e-12);
  // Under the floor threshold nothing is predicted.
  EXPECT_EQ(ScoreRoomMap(OfflinePrediction(m, Eigen::Vector2d(2, 1.5), layout, inpainter, 0.7), Truth()).predicted, 0);
  // Nor under the type-confidence threshold (the EAM's eam_min_prediction): here every type is a sure kitchen (1).
  inpainter.confidence = 0.4f;
  EXPECT_EQ(ScoreRoomMap(OfflinePrediction(m, Eigen::Vector2d(2, 1.5), layout, inpainter, 0.5, false, 0.5), Truth()).predicted, 0);
  EXPECT_EQ(ScoreRoomMap(OfflinePrediction(m, Eigen::Vector2d(2, 1.5), layout, inpainter, 0.5, false, 0.3), Truth()).predicted,
            20 * 15);
}

TEST(EamProtocol, TheAgentsScoreItsPredictionsOutsideAndItsInput) {
  const scenes::Layout layout = diffusion::testing::TwoRooms();
  agent::RoomTypeMap m = BedroomSeenAsOffice();
  // Predicted: the kitchen's 300 cells as kitchens, and 100 cells south of the house (outside every room).
  const RoomTruth t = Truth();
  int outside = 0;
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const size_t i = static_cast<size_t>(r) * kCols + c;
      const int gt = t.room_type.at<int32_t>(r, c);
      if (gt == kKitchen || (r < 4 && c < 25 && outside < 100)) {
        outside += gt != kKitchen;
        m.predicted[i] = 1;
        m.type[i] = static_cast<int8_t>(kKitchen);
      }
    }
  }
  ASSERT_EQ(outside, 100);
  KitchenEverywhere inpainter;
  const ShareScore s = ScoreAtShare(m, Eigen::Vector2d(2, 1.5), t, layout, &inpainter, 0.5);
  EXPECT_NEAR(s.epp, 1.0, 1e-12);
  EXPECT_NEAR(s.precision, 1.0, 1e-12);  // outside cells are in no count of EPP...
  EXPECT_NEAR(s.outside, 100.0 / (300 + 100), 1e-12);  // ...so they are counted here
  EXPECT_NEAR(s.perfect, 1.0, 1e-12);
  EXPECT_NEAR(s.offline_epp, 1.0, 1e-12);
  EXPECT_EQ(s.input_rooms_right, 0.0);  // the input's rooms are offices on a bedroom
  EXPECT_TRUE(std::isnan(s.wall_precision));  // the map has no obstacles: no walls in the input
  EXPECT_FALSE(s.wall_recall > 0.0);
  // Without an inpainter there is no offline figure.
  EXPECT_TRUE(std::isnan(ScoreAtShare(m, Eigen::Vector2d(2, 1.5), t, layout, nullptr, 0.5).offline_epp));
  // The offline ceiling takes the agent's confidence rule: types 0.4 sure fall under 0.5, not under 0.3;
  // the agent's own figures are its map's, whatever the rule.
  inpainter.confidence = 0.4f;
  const ShareScore strict = ScoreAtShare(m, Eigen::Vector2d(2, 1.5), t, layout, &inpainter, 0.5, {}, false, 0.5);
  EXPECT_NEAR(strict.offline_epp, 0.0, 1e-12);
  EXPECT_NEAR(strict.epp, 1.0, 1e-12);
  EXPECT_NEAR(ScoreAtShare(m, Eigen::Vector2d(2, 1.5), t, layout, &inpainter, 0.5, {}, false, 0.3).offline_epp, 1.0, 1e-12);
}

TEST(EamProtocol, WallsOnThePlansWallsAreRightAndFound) {
  // The map's obstacles exactly on the plan's walls (x = 0, 4, 8; y = 0, 3), seen with the bedroom.
  const scenes::Layout layout = diffusion::testing::TwoRooms(/*door=*/false);
  agent::RoomTypeMap m = BedroomSeenAsOffice();
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const Eigen::Vector2d p = m.Center(r, c);
      const bool on_x = std::abs(p.x()) < 0.11 || std::abs(p.x() - 4) < 0.11 || std::abs(p.x() - 8) < 0.11;
      const bool on_y = std::abs(p.y()) < 0.11 || std::abs(p.y() - 3) < 0.11;
      const bool inside = p.x() > -0.15 && p.x() < 8.15 && p.y() > -0.15 && p.y() < 3.15;
      if (!inside || !(on_x || on_y)) continue;
      const size_t i = static_cast<size_t>(r) * kCols + c;
      m.obstacle[i] = 1;
      m.type[i] = -1;
      if (p.x() < 4.15) m.observed[i] = 1;
    }
  }
  const ShareScore s = ScoreAtShare(m, Eigen::Vector2d(2, 1.5), Truth(), layout, nullptr, 0.5);
  EXPECT_GT(s.wall_precision, 0.95) << s.wall_precision;
  EXPECT_GT(s.wall_recall, 0.9) << s.wall_recall;
  // Shifted 0.6 m east and north, the same walls are mostly wrong.
  agent::RoomTypeMap shifted = m;
  shifted.origin += Eigen::Vector2d(0.6, 0.6);
  EXPECT_LT(ScoreAtShare(shifted, Eigen::Vector2d(2.6, 2.1), Truth(), layout, nullptr, 0.5).wall_precision, 0.3);
}

class BedForBedrooms final : public agent::sbert::SceneClassifier {
 public:
  std::vector<double> Classify(const std::vector<std::string>& objects) const override {
    std::vector<double> p(api::kNumRoomTypes, 0.01);
    for (const std::string& o : objects) p[o == "bed" ? kBedroom : static_cast<int>(RoomType::kLivingRoom)] += 1.0;
    return p;
  }
  std::string name() const override { return "fake"; }
};

TEST(EamProtocol, TheClassifiersCeilingOnTheTrueRoomsObjectLists) {
  scenes::Layout layout = diffusion::testing::TwoRooms();
  scenes::ObjectInstance bed;
  bed.id = 1;
  bed.category = api::ObjectCategory::kBed;
  bed.room = 0;
  layout.objects.push_back(bed);
  const ListCeiling l = ClassifyRoomLists(layout, *agent::eam::FromSceneClassifier(std::make_shared<BedForBedrooms>()));
  EXPECT_EQ(l.rooms, 2);
  EXPECT_EQ(l.rooms_right, 1);  // the kitchen has no objects: wrong
  EXPECT_NEAR(l.area_right / l.area, 0.5, 1e-9);
  scenes::ObjectInstance sink = bed;
  sink.id = 2;
  sink.category = api::ObjectCategory::kSink;
  sink.room = 1;
  layout.objects.push_back(sink);
  EXPECT_EQ(ClassifyRoomLists(layout, *agent::eam::FromSceneClassifier(std::make_shared<BedForBedrooms>())).rooms_right, 1);  // a living room from the sink: wrong
}

TEST(EamProtocol, WithTheTrueRoomsAsRegionsEachRoomTakesItsObjectCellsAnswer) {
  const scenes::Layout layout = diffusion::testing::TwoRooms();
  const auto classifier = agent::eam::FromSceneClassifier(std::make_shared<BedForBedrooms>());
  // The bedroom seen and believed an office, a bed found in it; 10 kitchen
  // cells seen, with nothing found there.
  agent::RoomTypeMap m = BedroomSeenAsOffice();
  m.object.assign(m.size(), -1);
  m.object[static_cast<size_t>(10) * kCols + 12] = static_cast<int8_t>(api::ObjectCategory::kBed);
  m.object[static_cast<size_t>(11) * kCols + 12] = static_cast<int8_t>(api::ObjectCategory::kBed);
  int bedroom = 0;
  for (uint8_t o : m.observed) bedroom += o;
  for (int c = 30; c < 40; ++c) m.observed[static_cast<size_t>(10) * kCols + c] = 1;
  ShareScore s;
  TrueRoomLists(m, layout, *classifier, s);
  EXPECT_NEAR(s.true_rooms_suc, static_cast<double>(bedroom) / (bedroom + 10), 1e-12);
  EXPECT_NEAR(s.empty_rooms, 10.0 / (bedroom + 10), 1e-12);
  EXPECT_EQ(ScoreRoomMap(m, Truth()).observed_correct, 0);  // the map's own office is wrong everywhere
  // A sink found in the kitchen: its list is classified (a living room: wrong), and no room is empty.
  m.object[static_cast<size_t>(12) * kCols + 35] = static_cast<int8_t>(api::ObjectCategory::kSink);
  TrueRoomLists(m, layout, *classifier, s);
  EXPECT_NEAR(s.true_rooms_suc, static_cast<double>(bedroom) / (bedroom + 10), 1e-12);
  EXPECT_EQ(s.empty_rooms, 0.0);
  // Nothing seen: no figures; a map without an object layer is an error.
  ShareScore none;
  agent::RoomTypeMap unseen = EmptyMap();
  unseen.object.assign(unseen.size(), -1);
  TrueRoomLists(unseen, layout, *classifier, none);
  EXPECT_TRUE(std::isnan(none.true_rooms_suc));
  EXPECT_TRUE(std::isnan(none.empty_rooms));
  EXPECT_THROW(TrueRoomLists(EmptyMap(), layout, *classifier, none), Error);
}

}  // namespace
}  // namespace zsn::bench
