#include "scenes/mesh/furniture_models.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/furnish/furnisher.h"
#include "scenes/mesh/scene_file.h"
#include "scenes/procgen/house_generator.h"

namespace zsn::scenes {
namespace {

TEST(Properties, ParsesTheCatalogueFormat) {
  const auto p = ParseProperties(
      "# a comment\n! another\nid#1=Lib#bed\nname#1 = Double bed\ncategory#1=Bedroom\n"
      "name#2=Caf\\u00e9 table\nmodel#2=/a/b.obj\nlong#3=one \\\n  two\n");
  EXPECT_EQ(p.at("id#1"), "Lib#bed");
  EXPECT_EQ(p.at("name#1"), "Double bed");
  EXPECT_EQ(p.at("name#2"), "Caf\xc3\xa9 table");
  EXPECT_EQ(p.at("long#3"), "one two");
  EXPECT_EQ(p.count("# a comment"), 0u);
}

class Catalogue : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { catalog_ = FurnitureCatalog::Load(); }
  void SetUp() override {
    if (!std::filesystem::exists(kSweetHome3dDir)) {
      GTEST_SKIP() << kSweetHome3dDir << " is absent (Debian package sweethome3d-furniture, installed by .ci/install)";
    }
  }
  static std::shared_ptr<FurnitureCatalog> catalog_;
};
std::shared_ptr<FurnitureCatalog> Catalogue::catalog_;

TEST_F(Catalogue, HasModelsForTheObjectNavTargets) {
  EXPECT_GT(catalog_->models().size(), 500u);
  for (const char* asset : {"Bed", "Chair", "Sofa", "Toilet", "Television", "HousePlant", "DiningTable", "Bathtub"}) {
    EXPECT_FALSE(catalog_->Matches(asset).empty()) << asset;
  }
  for (const FurnitureModel* m : catalog_->Matches("Toilet")) {
    EXPECT_EQ(m->name.find("paper"), std::string::npos) << m->name;
  }
}

TEST_F(Catalogue, ModelsComeInThePieceFrame) {
  // The model's own extent, mapped into the piece frame, must have the
  // catalogue's proportions: width along x, depth along y, height along z.
  int checked = 0;
  for (const char* asset : {"Bed", "Sofa", "Toilet", "DiningTable", "Fridge", "Bathtub"}) {
    const auto matches = catalog_->Matches(asset);
    for (size_t i = 0; i < matches.size() && i < 3; ++i) {
      const FurnitureModel& m = *matches[i];
      const Vec3 e = catalog_->NativeExtent(m);
      const Vec3 want = m.size_cm / m.size_cm.maxCoeff();
      const Vec3 got = e / e.maxCoeff();
      EXPECT_LT((want - got).cwiseAbs().maxCoeff(), 0.12) << m.name << " " << m.library << " want " << want.transpose()
                                                             << " got " << got.transpose();
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
}

TEST_F(Catalogue, GeometryFitsTheSizeAndTheBudget) {
  const FurnitureModel& m = *catalog_->Matches("Sofa").front();
  const Vec3 size(2.0, 0.9, 0.8);
  const auto parts = catalog_->Geometry(m, size, 300);
  ASSERT_FALSE(parts.empty());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  size_t triangles = 0;
  for (const MeshPart& p : parts) {
    triangles += p.triangles();
    for (const auto& v : p.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  EXPECT_NEAR(hi.x() - lo.x(), 2.0, 1e-3);
  EXPECT_NEAR(hi.y() - lo.y(), 0.9, 1e-3);
  EXPECT_NEAR(lo.z(), 0.0, 1e-4);
  EXPECT_NEAR(hi.z(), 0.8, 1e-3);
  EXPECT_NEAR(0.5f * (lo.x() + hi.x()), 0.0, 1e-3);
  if (catalog_->Triangles(m) > 300) {
    EXPECT_LE(triangles, 450u);
  }
}

TEST_F(Catalogue, FurnishedHouseKeepsItsBudgetAndRoundTrips) {
  Layout l = GenerateHouse(9);
  Furnish(l, 9);
  AssignModels(l, *catalog_, 9);
  Layout again = GenerateHouse(9);
  Furnish(again, 9);
  AssignModels(again, *catalog_, 9);
  for (size_t i = 0; i < l.objects.size(); ++i) EXPECT_EQ(l.objects[i].mesh, again.objects[i].mesh);
  HouseMeshOptions options;
  options.models = catalog_.get();
  options.triangle_budget = 40000;
  const HouseMesh mesh = BuildHouseMesh(l, options);
  EXPECT_LE(mesh.triangles(), 40000u * 11 / 10);
  EXPECT_GE(mesh.triangles(), 40000u / 2);
  const auto dir = std::filesystem::temp_directory_path() / "zsn_models_scene";
  const SceneFile s = LoadScene(ExportScene((dir / "h").string(), l, mesh));
  EXPECT_EQ(s.mesh.triangles(), mesh.triangles());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace zsn::scenes

namespace zsn::scenes {
namespace {

// Seats have their backs behind them: in the piece frame the front faces +y, so
// the tall part of a sofa or an armchair lies at y < 0 (against the wall).
TEST_F(Catalogue, SeatsFaceForward) {
  int checked = 0, facing = 0;
  for (const char* asset : {"Sofa", "ArmChair"}) {
    for (const FurnitureModel* m : catalog_->Matches(asset)) {
      const auto parts = catalog_->Geometry(*m, Vec3(1.0, 1.0, 1.0), 1u << 30);
      double back = 0.0, front = 0.0;
      size_t nb = 0, nf = 0;
      for (const MeshPart& p : parts) {
        for (const auto& v : p.vertices) {
          if (v.z() < 0.6f) continue;  // only what rises above the seat
          if (v.y() < 0.0f) {
            back += 1;
            ++nb;
          } else {
            front += 1;
            ++nf;
          }
        }
      }
      ++checked;
      facing += nb > nf;
    }
  }
  ASSERT_GE(checked, 5);
  // Nearly all: a few catalogue models are symmetric or face sideways.
  EXPECT_GE(facing, checked * 3 / 4) << facing << " of " << checked << " seats face +y";
}

}  // namespace
}  // namespace zsn::scenes
