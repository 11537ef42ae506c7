#include "scenes/layout/layout_json.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "tests/scenes/fixtures.h"

namespace zsn::scenes {
namespace {

using nlohmann::json;

std::string ErrorOf(const json& j) {
  try {
    LayoutFromJson(j, "case.json");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

TEST(LayoutJson, ReadsTheInlineHouse) {
  const Layout l = testing::TwoRooms();
  ASSERT_EQ(l.rooms.size(), 2u);
  EXPECT_EQ(l.rooms[1].type, api::RoomType::kLivingRoom);
  EXPECT_EQ(l.rooms[1].source_label, "living");
  ASSERT_EQ(l.doors.size(), 2u);
  EXPECT_DOUBLE_EQ(l.doors[0].width(), 1.0);
  EXPECT_TRUE(l.doors[1].exterior);
  EXPECT_EQ(l.exterior_door, 1);
  EXPECT_DOUBLE_EQ(l.windows[0].sill, 0.9);
  ASSERT_EQ(l.objects.size(), 1u);
  EXPECT_EQ(l.objects[0].category, api::ObjectCategory::kBed);
  EXPECT_EQ(l.objects[0].placement, Placement::kWall);
}

TEST(LayoutJson, RoundTripsExactly) {
  Layout l = testing::TwoRooms();
  // Values that print badly with too few digits.
  l.rooms[0].polygon[1] = Vec2(0.1 + 0.2, 1.0 / 3.0);
  l.objects[0].yaw = M_PI / 7.0;
  l.objects[0].position.z() = 1e-17;
  const std::string once = LayoutToString(l);
  const Layout back = LayoutFromJson(json::parse(once), "once");
  EXPECT_EQ(LayoutToString(back), once);
  EXPECT_EQ(back.rooms[0].polygon[1], l.rooms[0].polygon[1]);
  EXPECT_EQ(back.objects[0].yaw, l.objects[0].yaw);
  EXPECT_EQ(back.objects[0].position, l.objects[0].position);
}

TEST(LayoutJson, FileRoundTripLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "zsn_layout_json_test";
  std::filesystem::remove_all(dir);
  const std::string path = (dir / "house.layout.json").string();
  WriteLayoutFile(path, testing::TwoRooms());
  EXPECT_EQ(LayoutToString(ReadLayoutFile(path)), LayoutToString(testing::TwoRooms()));
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(LayoutJson, ErrorsNameTheKey) {
  json j = json::parse(testing::kTwoRooms);
  j["rooms"][1]["colour"] = "red";
  EXPECT_NE(ErrorOf(j).find("case.json: rooms[1]: unknown key 'colour'"), std::string::npos)
      << ErrorOf(j);

  j = json::parse(testing::kTwoRooms);
  j["rooms"][0]["type"] = "ballroom";
  EXPECT_NE(ErrorOf(j).find("rooms[0].type: unknown room type 'ballroom'"), std::string::npos);

  j = json::parse(testing::kTwoRooms);
  j["walls"][2].erase("thickness");
  EXPECT_NE(ErrorOf(j).find("walls[2]: missing key 'thickness'"), std::string::npos);

  j = json::parse(testing::kTwoRooms);
  j["rooms"][0]["polygon"][2] = json::array({1.0});
  EXPECT_NE(ErrorOf(j).find("rooms[0].polygon[2]: expected [x, y]"), std::string::npos);

  j = json::parse(testing::kTwoRooms);
  j["objects"][0]["id"] = 0;
  EXPECT_NE(ErrorOf(j).find("objects[0].id: expected an instance id > 0"), std::string::npos);

  j = json::parse(testing::kTwoRooms);
  j["exterior_door"] = 5;
  EXPECT_NE(ErrorOf(j).find("exterior_door"), std::string::npos);

  j = json::parse(testing::kTwoRooms);
  j["format"] = "other";
  EXPECT_NE(ErrorOf(j).find("format: expected"), std::string::npos);
}

TEST(LayoutJson, BadFilesAreErrorsNamingThePath) {
  EXPECT_THROW(ReadLayoutFile("/nonexistent/house.layout.json"), IoError);
  const auto path = std::filesystem::temp_directory_path() / "zsn_bad.layout.json";
  WriteFileAtomic(path.string(), "{ not json");
  try {
    ReadLayoutFile(path.string());
    FAIL() << "expected a FormatError";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  std::filesystem::remove(path);
}

// Fuzzing's first find: a number too large for a double is the JSON
// library's out_of_range, not its parse_error; it escaped unnamed.
TEST(LayoutJson, ANumberTooLargeIsANamedError) {
  try {
    ParseLayout("[1040e3709551615]", "big.layout.json");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("big.layout.json: not valid JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace zsn::scenes
