#include "agent/diffusion/inpainter.h"

#include <gtest/gtest.h>

#include <numeric>

#include "core/error.h"
#include "tests/agent/diffusion/test_plans.h"

namespace zsn::agent::diffusion {
namespace {

using testing::Paint;
constexpr uint8_t kBed = static_cast<uint8_t>(api::RoomType::kBedroom);
constexpr uint8_t kKitchen = static_cast<uint8_t>(api::RoomType::kKitchen);
constexpr uint8_t kHall = static_cast<uint8_t>(api::RoomType::kHallway);

void ExpectDistributions(const RoomPrediction& p) {
  for (int i = 0; i < p.size * p.size; ++i) {
    const float s = std::accumulate(p.at(i), p.at(i) + kNumRooms, 0.0f);
    ASSERT_NEAR(s, 1.0f, 1e-4) << "cell " << i;
    ASSERT_GE(p.confidence[i], 0.0f);
    ASSERT_LE(p.confidence[i], 1.0f + 1e-6f);
  }
}

// A 16-cell plan: bedroom on the left, kitchen on the right, unknown between.
PlanGrid LeftRight() {
  PlanGrid g(16, kUnknown);
  Paint(g, 0, 16, 0, 4, kBed);
  Paint(g, 0, 16, 12, 16, kKitchen);
  return g;
}

PlanPriors BedroomsNextToHalls() {
  PlanGrid g(16, kOutside);
  Paint(g, 0, 16, 0, 7, kBed);
  Paint(g, 0, 16, 7, 8, kWall);
  Paint(g, 0, 16, 8, 16, kHall);
  return CountPriors({g});
}

TEST(NearestRoomFill, UnknownCellsTakeTheClosestObservedRoom) {
  const RoomPrediction p = MakeNearestRoomFill(16)->Inpaint(LeftRight());
  ExpectDistributions(p);
  EXPECT_EQ(p.Argmax(5 * 16 + 5), kBed);
  EXPECT_EQ(p.Argmax(5 * 16 + 10), kKitchen);
  EXPECT_EQ(p.Argmax(0), kBed);
  EXPECT_FLOAT_EQ(p.at(0)[kBed], 1.0f);
}

TEST(CountPriors, CountsAreaSharesAndNeighbours) {
  const PlanPriors p = BedroomsNextToHalls();
  EXPECT_EQ(p.plans, 1);
  EXPECT_NEAR(p.area[kBed], 7.0 / 15, 1e-9);
  EXPECT_NEAR(p.area[kHall], 8.0 / 15, 1e-9);
  EXPECT_NEAR(p.adjacent[kBed][kHall], 1.0, 1e-9);
  EXPECT_NEAR(p.adjacent[kHall][kBed], 1.0, 1e-9);
  EXPECT_NEAR(p.adjacent[kKitchen][kHall], p.area[kHall], 1e-9);  // never seen: the area shares
}

TEST(MajorityFill, TheObservedMajorityOrThePrior) {
  const PlanPriors priors = BedroomsNextToHalls();
  PlanGrid g = LeftRight();
  Paint(g, 0, 16, 11, 12, kKitchen);  // the kitchen is now larger
  const RoomPrediction p = MakeMajorityFill(priors, 16)->Inpaint(g);
  ExpectDistributions(p);
  EXPECT_EQ(p.Argmax(5 * 16 + 6), kKitchen);
  EXPECT_EQ(p.Argmax(0), kBed);  // observed cells keep their type
  const RoomPrediction none = MakeMajorityFill(priors, 16)->Inpaint(PlanGrid(16, kUnknown));
  EXPECT_EQ(none.Argmax(3), kHall);
}

TEST(AdjacencyFill, NearCellsContinueTheRoomFarCellsTakeItsLikelyNeighbour) {
  PlanGrid g(16, kUnknown);
  Paint(g, 0, 16, 0, 3, kBed);
  const RoomPrediction p = MakeAdjacencyFill(BedroomsNextToHalls(), 16, 1.0)->Inpaint(g);
  ExpectDistributions(p);
  EXPECT_EQ(p.Argmax(5 * 16 + 4), kBed);   // 0.25 m from the bedroom
  EXPECT_EQ(p.Argmax(5 * 16 + 12), kHall);  // 2.5 m away: next to a bedroom is a hallway
}

TEST(Fills, DefinedAnswersAtTheEdges) {
  const PlanPriors priors = BedroomsNextToHalls();
  std::vector<std::unique_ptr<Inpainter>> fills;
  fills.push_back(MakeNearestRoomFill(16));
  fills.push_back(MakeMajorityFill(priors, 16));
  fills.push_back(MakeAdjacencyFill(priors, 16));
  PlanGrid full(16, kBed);
  Paint(full, 0, 16, 8, 9, kWall);
  for (const auto& f : fills) {
    SCOPED_TRACE(f->name());
    ExpectDistributions(f->Inpaint(PlanGrid(16, kUnknown)));  // nothing observed
    const RoomPrediction p = f->Inpaint(full);                // nothing unknown
    for (int i = 0; i < 16 * 16; ++i) {
      if (IsRoom(full.cells[i])) {
        ASSERT_EQ(p.Argmax(i), full.cells[i]);
      }
    }
    EXPECT_THROW(f->Inpaint(PlanGrid(8, kUnknown)), FormatError);
  }
}

}  // namespace
}  // namespace zsn::agent::diffusion
