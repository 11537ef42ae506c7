#include "scenes/dataset/batch_import.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "tests/scenes/data_dir.h"

namespace zsn::scenes {
namespace {

namespace fs = std::filesystem;

TEST(BatchImport, ReportsEveryPlanAndGoesOn) {
  const fs::path dir = fs::temp_directory_path() / ("zsn_batch_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  WriteFileAtomic((dir / "a/good.txt").string(),
                  "0 0 400 0 wall 1 1\n400 0 400 300 wall 1 1\n400 300 0 300 wall 1 1\n0 300 0 0 wall 1 1\n"
                  "300 300 380 300 door 1 1\n190 140 210 160 bedroom 1 1\n");
  WriteFileAtomic((dir / "a/bad.txt").string(), "0 0 x 0 wall\n");
  WriteFileAtomic((dir / "b/nolabel.txt").string(), "0 0 400 0 wall 1 1\n300 0 380 0 door 1 1\n");
  const auto plans = ListPlans("r2v", dir.string());
  ASSERT_EQ(plans, (std::vector<std::string>{"a/bad.txt", "a/good.txt", "b/nolabel.txt"}));
  const ImportReport r = ImportPlans("r2v", dir.string(), plans);
  EXPECT_EQ(r.imported(), 1);
  EXPECT_EQ(r.rejected(), 1);
  EXPECT_EQ(r.errors(), 1);
  EXPECT_EQ(r.layouts.size(), 1u);
  EXPECT_EQ(r.layouts[0].name, "r2v-a-good");
  const std::string csv = r.Csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "plan,status,reason");
  EXPECT_NE(csv.find("a/good.txt,imported,\n"), std::string::npos);
  EXPECT_NE(csv.find("b/nolabel.txt,rejected,no rooms (no room labels)"), std::string::npos);
  EXPECT_NE(csv.find("a/bad.txt,error,"), std::string::npos);
  EXPECT_NE(r.Summary().find("3 plans read, 1 imported"), std::string::npos);
  EXPECT_THROW(ListPlans("r2v", (dir / "missing").string()), IoError);
  EXPECT_THROW(ImportPlans("lidar", dir.string(), plans), Error);
  fs::remove_all(dir);
}

TEST(BatchImport, AHouseCheckRejectsWithItsReason) {
  const fs::path dir = fs::temp_directory_path() / ("zsn_batch_check_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  WriteFileAtomic((dir / "good.txt").string(),
                  "0 0 400 0 wall 1 1\n400 0 400 300 wall 1 1\n400 300 0 300 wall 1 1\n0 300 0 0 wall 1 1\n"
                  "300 300 380 300 door 1 1\n190 140 210 160 bedroom 1 1\n");
  size_t floors = 0;
  const HouseCheck reject = [&](const Layout& l, const HouseMesh& mesh) {
    for (const MeshPart& p : mesh.parts) floors += p.kind == MeshKind::kFloor;
    return l.name == "r2v-good" ? std::string("unreachable rooms (geometry): bedroom#0") : std::string();
  };
  const ImportReport r = ImportPlans("r2v", dir.string(), {"good.txt"}, reject);
  EXPECT_GT(floors, 0u);  // it was given the built structure
  EXPECT_EQ(r.imported(), 0);
  EXPECT_EQ(r.rejected(), 1);
  EXPECT_TRUE(r.layouts.empty());
  EXPECT_NE(r.Csv().find("good.txt,rejected,unreachable rooms (geometry): bedroom#0"), std::string::npos);
  EXPECT_NE(r.Summary().find("rejected 1: unreachable rooms (geometry)"), std::string::npos);
  const ImportReport pass = ImportPlans("r2v", dir.string(), {"good.txt"}, [](const Layout&, const HouseMesh&) { return std::string(); });
  EXPECT_EQ(pass.imported(), 1);
  fs::remove_all(dir);
}

TEST(BatchImport, AtLeastNinetyPercentOfTheR2vPlans) {
  ZSN_REQUIRE_SHARED_DATA("r2v-floorplans/plans");
  const std::string root = testing::SharedDataDir() + "/r2v-floorplans/plans";
  const auto plans = ListPlans("r2v", root);
  EXPECT_EQ(plans.size(), 1134u);
  const ImportReport r = ImportPlans("r2v", root, plans);
  EXPECT_GE(r.imported(), static_cast<int>(0.9 * plans.size())) << r.Summary();
  EXPECT_EQ(r.errors(), 0);
}

}  // namespace
}  // namespace zsn::scenes
