#include "scenes/mesh/scene_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/furnish/furnisher.h"
#include "scenes/layout/file_io.h"
#include "scenes/layout/layout_json.h"
#include "scenes/procgen/house_generator.h"
#include "core/error.h"
#include <nlohmann/json.hpp>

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

namespace zsn::scenes {
namespace {

// Any assimp format with a sidecar: a z-up OBJ written by hand.
TEST_F(SceneFileTest, LoadsAUsersObjWithASidecar) {
  std::filesystem::create_directories(dir_);
  WriteFileAtomic((dir_ / "room.obj").string(),
                  "o floor_0\nv 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nf 1 2 3\nf 1 3 4\n"
                  "o object_1\nv 1 1 0\nv 2 1 0\nv 1.5 1 1\nf 5 6 7\n");
  nlohmann::json layout = LayoutToJson(GenerateHouse(1));
  const nlohmann::json sidecar = {
      {"format", kSceneFormat}, {"version", kSceneVersion}, {"mesh", "room.obj"}, {"up", "z"},
      {"nodes", {{{"name", "floor_0"}, {"kind", "floor"}, {"room", 0}, {"instance_id", 0}, {"vertices", 4}, {"triangles", 2}},
                 {{"name", "object_1"}, {"kind", "object"}, {"room", 0}, {"instance_id", 1}, {"vertices", 3}, {"triangles", 1},
                  {"category", "chair"}}}},
      {"layout", layout}};
  WriteFileAtomic((dir_ / "room.scene.json").string(), sidecar.dump());
  const SceneFile s = LoadScene((dir_ / "room.scene.json").string());
  ASSERT_EQ(s.nodes.size(), 2u);
  EXPECT_EQ(s.mesh.parts[0].triangles(), 2u);
  EXPECT_EQ(s.nodes[1].category, "chair");
  EXPECT_NEAR(s.bounds_max.x(), 4.0, 1e-6);
  EXPECT_NEAR(s.bounds_max.y(), 3.0, 1e-6);
  EXPECT_NEAR(s.bounds_max.z(), 1.0, 1e-6);  // z-up kept as it is

  // A sidecar naming a node the mesh lacks.
  nlohmann::json bad = sidecar;
  bad["nodes"][1]["name"] = "object_9";
  WriteFileAtomic((dir_ / "bad.scene.json").string(), bad.dump());
  try {
    LoadScene((dir_ / "bad.scene.json").string());
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("nodes[1]: the mesh has no node named 'object_9'"), std::string::npos) << e.what();
  }
}

// A sidecar could name a mesh anywhere on disk, and a key of the wrong type
// escaped as a JSON library exception.
TEST_F(SceneFileTest, SidecarKeysOfTheWrongKindOrPlaceAreNamed) {
  Layout l = GenerateHouse(6);
  const std::string sidecar = ExportScene((dir_ / "k").string(), l, BuildHouseMesh(l));
  const nlohmann::json good = nlohmann::json::parse(ReadFile(sidecar));
  auto message = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[key] = value;
    WriteFileAtomic(sidecar, j.dump());
    try {
      LoadScene(sidecar);
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("mesh", "../../k.glb").find("mesh: '../../k.glb' leaves its folder"), std::string::npos);
  EXPECT_NE(message("mesh", "/tmp/k.glb").find("is absolute"), std::string::npos);
  EXPECT_NE(message("mesh", 3).find("mesh: expected a string"), std::string::npos);
  EXPECT_NE(message("up", nullptr).find("up: expected a string"), std::string::npos);
  EXPECT_NE(message("nodes", "all").find("nodes: expected an array"), std::string::npos);
}

}  // namespace
}  // namespace zsn::scenes
