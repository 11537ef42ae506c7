#include "scenes/mesh/scene_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/furnish/furnisher.h"
#include "scenes/layout/file_io.h"
#include "scenes/layout/layout_json.h"
#include "scenes/procgen/house_generator.h"
#include "sim/api/error.h"

namespace zsn::scenes {
namespace {

namespace fs = std::filesystem;

class SceneFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("zsn_scene_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SceneFileTest, ExportThenLoadPreservesGeometryAndSemantics) {
  Layout l = GenerateHouse(5);
  Furnish(l, 5);
  const HouseMesh mesh = BuildHouseMesh(l);
  const std::string sidecar = ExportScene((dir_ / "house").string(), l, mesh);
  EXPECT_TRUE(fs::exists(dir_ / "house.glb"));
  const SceneFile s = LoadScene(sidecar);
  EXPECT_EQ(LayoutToString(s.layout), LayoutToString(l));
  ASSERT_EQ(s.mesh.parts.size(), mesh.parts.size());
  EXPECT_EQ(s.mesh.triangles(), mesh.triangles());
  // glTF export may share identical vertices, so compare triangles corner by corner.
  EXPECT_LE(s.mesh.vertices(), mesh.vertices());
  for (size_t i = 0; i < mesh.parts.size(); ++i) {
    const MeshPart& a = mesh.parts[i];
    const MeshPart& b = s.mesh.parts[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.instance_id, b.instance_id);
    ASSERT_EQ(a.indices.size(), b.indices.size()) << a.name;
    // Back in the plan frame (the file is y-up).
    for (size_t k = 0; k < a.indices.size(); ++k) {
      EXPECT_LT((a.vertices[a.indices[k]] - b.vertices[b.indices[k]]).norm(), 1e-5f) << a.name;
    }
    EXPECT_LT((a.colour - b.colour).norm(), 1e-5f);
  }
  for (const SceneNode& n : s.nodes) {
    if (n.kind != MeshKind::kObject) continue;
    bool found = false;
    for (const ObjectInstance& o : l.objects) {
      if (o.id == n.instance_id) {
        found = true;
        EXPECT_EQ(n.category, api::ObjectCategoryName(o.category));
      }
    }
    EXPECT_TRUE(found) << n.name;
  }
  EXPECT_NEAR(s.bounds_min.z(), 0.0, 1e-5);
  EXPECT_NEAR(s.bounds_max.z(), l.wall_height, 1e-5);
  // Nothing temporary left behind.
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos);
}

TEST_F(SceneFileTest, BadScenesNameTheProblem) {
  Layout l = GenerateHouse(6);
  const std::string sidecar = ExportScene((dir_ / "h").string(), l, BuildHouseMesh(l));
  fs::remove(dir_ / "h.glb");
  try {
    LoadScene(sidecar);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("h.glb does not exist"), std::string::npos) << e.what();
  }
  WriteFileAtomic((dir_ / "h.glb").string(), "not a mesh at all");
  try {
    LoadScene(sidecar);
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("assimp could not read it"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace zsn::scenes
