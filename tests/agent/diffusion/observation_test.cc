#include "agent/diffusion/observation.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/agent/diffusion/test_plans.h"

namespace zsn::agent::diffusion {
namespace {

constexpr uint8_t kBed = static_cast<uint8_t>(api::RoomType::kBedroom);
constexpr uint8_t kKitchen = static_cast<uint8_t>(api::RoomType::kKitchen);

TEST(Look, AWallHidesWhatIsBehindItButIsSeenItself) {
  PlanGrid g(21, kBed);
  testing::Paint(g, 0, 21, 12, 13, kWall);  // a wall along column 12
  std::vector<uint8_t> mask(g.cells.size(), 0);
  Look(g, 10, 8, 8.0, mask);
  EXPECT_TRUE(mask[10 * 21 + 8]);
  EXPECT_TRUE(mask[10 * 21 + 11]);
  EXPECT_TRUE(mask[10 * 21 + 12]);   // the wall
  EXPECT_FALSE(mask[10 * 21 + 13]);  // behind it
  EXPECT_FALSE(mask[10 * 21 + 15]);
  EXPECT_TRUE(mask[10 * 21 + 0]);    // 8 cells away: the edge of the view
  EXPECT_TRUE(mask[2 * 21 + 8]);     // 8 cells straight up
  EXPECT_FALSE(mask[1 * 21 + 8]);    // 9 cells
}

TEST(Explore, ReachesTheAskedShareAndIsSeeded) {
  const PlanGrid truth = Rasterize(testing::TwoRooms());
  for (const double f : {0.2, 0.4, 0.6}) {
    const Observation a = Explore(truth, f, 7), b = Explore(truth, f, 7);
    EXPECT_GE(a.fraction, f);
    EXPECT_LT(a.fraction, f + 0.35);
    EXPECT_EQ(a.mask, b.mask);
    for (size_t i = 0; i < truth.cells.size(); ++i) {
      EXPECT_EQ(a.known.cells[i], a.mask[i] ? truth.cells[i] : kUnknown);
    }
  }
  EXPECT_NE(Explore(truth, 0.3, 1).mask, Explore(truth, 0.3, 2).mask);
}

TEST(Explore, NeverSeesIntoARoomItCannotReach) {
  const PlanGrid truth = Rasterize(testing::TwoRooms(/*door=*/false));
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const Observation o = Explore(truth, 0.9, seed);  // more than one sealed room holds: the walk gives up
    int bed = 0, kitchen = 0;
    for (size_t i = 0; i < truth.cells.size(); ++i) {
      if (!o.mask[i]) continue;
      bed += truth.cells[i] == kBed;
      kitchen += truth.cells[i] == kKitchen;
    }
    EXPECT_TRUE(bed == 0 || kitchen == 0) << "seed " << seed << " saw through a wall";
    EXPECT_LT(o.fraction, 0.9);
    EXPECT_GT(o.fraction, 0.3);
  }
}

TEST(Explore, APlanWithoutFloorIsAnError) {
  EXPECT_THROW(Explore(PlanGrid(16, kOutside), 0.3, 0), Error);
  EXPECT_THROW(Hide(PlanGrid(16, kOutside), std::vector<uint8_t>(3, 0)), Error);
}

}  // namespace
}  // namespace zsn::agent::diffusion
