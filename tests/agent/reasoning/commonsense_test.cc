#include "agent/reasoning/commonsense.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "agent/reasoning/training/count_commonsense.h"
#include "core/error.h"
#include "core/file_io.h"
#include "tests/scenes/data_dir.h"

namespace zsn::agent::reasoning {
namespace {

using api::ObjectCategory;
using api::RoomType;

TEST(Commonsense, ShippedTablesSayWhereThingsAre) {
  const CommonsenseTables t = CommonsenseTables::Load(kCommonsensePath);
  const std::vector<double> toilet = t.RoomsGivenObject(ObjectCategory::kToilet);
  double sum = 0.0;
  int best = 0;
  for (int r = 0; r < api::kNumRoomTypes; ++r) {
    sum += toilet[r];
    if (toilet[r] > toilet[best]) best = r;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_EQ(best, static_cast<int>(RoomType::kBathroom));
  EXPECT_GT(t.ObjectInRoom(RoomType::kBedroom, ObjectCategory::kBed), 0.8);
  EXPECT_LT(t.ObjectInRoom(RoomType::kKitchen, ObjectCategory::kBed), 0.05);
  // A WC (no MP3D train rooms) reads the bathrooms: it holds a toilet.
  EXPECT_GT(t.ObjectInRoom(RoomType::kToilet, ObjectCategory::kToilet), 0.5);
  // Sinks and toilets share rooms far more than sofas and toilets.
  EXPECT_GT(t.Cooccurrence(ObjectCategory::kSink, ObjectCategory::kToilet),
            3 * t.Cooccurrence(ObjectCategory::kSofa, ObjectCategory::kToilet));
  EXPECT_EQ(t.Cooccurrence(ObjectCategory::kBed, ObjectCategory::kBed), 1.0);
}

TEST(Commonsense, NaiveBayesOverSeveralObjects) {
  const CommonsenseTables t = CommonsenseTables::Load(kCommonsensePath);
  const std::vector<double> p = t.RoomsGivenObjects({ObjectCategory::kStove, ObjectCategory::kRefrigerator});
  int best = 0;
  for (int r = 0; r < api::kNumRoomTypes; ++r) best = p[r] > p[best] ? r : best;
  EXPECT_EQ(best, static_cast<int>(RoomType::kKitchen));
}

TEST(Commonsense, JsonRoundTripsAndBadFilesAreNamed) {
  const CommonsenseTables t = CommonsenseTables::Load(kCommonsensePath);
  const CommonsenseTables back = CommonsenseTables::FromJson(t.ToJson(), "round trip");
  EXPECT_EQ(back.ToJson(), t.ToJson());
  EXPECT_THROW(CommonsenseTables::FromJson("{", "x.json"), FormatError);
  std::string text = t.ToJson();
  const std::string key = "\"prior\": ";
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at + key.size(), text.find(',', at) - at - key.size(), "1.5");
  try {
    CommonsenseTables::FromJson(text, "bad.json");
    FAIL() << "a prior of 1.5 was accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: rooms."), std::string::npos) << e.what();
  }
}

TEST(Commonsense, CountingTheSharedDataReproducesTheShippedTables) {
  ZSN_REQUIRE_SHARED_DATA("mp3d-rooms/mp3d_rooms_mpcat40_train.jsonl");
  const std::string data = ::zsn::testing::SharedDataDir();
  EXPECT_EQ(CountCommonsense(data).ToJson(), api::ReadFile(kCommonsensePath));
}

}  // namespace
}  // namespace zsn::agent::reasoning
