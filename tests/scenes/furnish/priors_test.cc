#include "scenes/furnish/priors.h"

#include <gtest/gtest.h>

#include <set>

#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "tests/scenes/data_dir.h"

namespace zsn::scenes {
namespace {

TEST(Priors, CommittedFileCoversTheHm3dTargets) {
  const FurniturePriors& p = FurniturePriors::Default();
  std::set<api::ObjectCategory> placeable;
  for (const auto& [room, list] : p.rooms) {
    for (const FurniturePrior& f : list) {
      EXPECT_GT(f.probability, 0.0);
      EXPECT_LE(f.probability, 1.0);
      if (f.probability >= 0.3) placeable.insert(f.category);
    }
  }
  for (api::ObjectCategory t : api::Hm3dTargets()) EXPECT_TRUE(placeable.count(t)) << api::ObjectCategoryName(t);
  // Beds belong in bedrooms, toilets in bathrooms.
  auto prob = [&](api::RoomType r, const std::string& asset) {
    for (const FurniturePrior& f : p.rooms.at(r)) {
      if (f.asset == asset) return f.probability;
    }
    return 0.0;
  };
  EXPECT_GT(prob(api::RoomType::kBedroom, "Bed"), 0.8);
  EXPECT_GT(prob(api::RoomType::kBathroom, "Toilet"), 0.6);
  EXPECT_EQ(prob(api::RoomType::kKitchen, "Bed"), 0.0);
}

TEST(Priors, JsonRoundTrip) {
  const FurniturePriors& p = FurniturePriors::Default();
  EXPECT_EQ(FurniturePriors::FromJson(p.ToJson(), "x").ToJson(), p.ToJson());
  EXPECT_THROW(FurniturePriors::FromJson(R"({"ballroom": []})", "x"), FormatError);
}

TEST(Priors, ReproducedFromTheSharedData) {
  ZSN_REQUIRE_SHARED_DATA("procthor/placement-annotations.json");
  const FurniturePriors fresh = ComputePriors(testing::SharedDataDir());
  EXPECT_EQ(fresh.ToJson(), ReadFile("scenes/furnish/priors.json"))
      << "scenes/furnish/priors.json is stale: run zsonbench scenes priors";
}

}  // namespace
}  // namespace zsn::scenes
