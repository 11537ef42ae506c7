#include "scenes/dataset/recipe.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/layout/file_io.h"
#include "scenes/layout/layout_json.h"
#include "core/error.h"

namespace zsn::scenes {
namespace {

namespace fs = std::filesystem;

std::string Write(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  WriteFileAtomic(path, text);
  return path;
}

class RecipeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("zsn_recipe_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RecipeTest, ReadsTheCommittedRecipes) {
  for (const char* name : {"procgen-train", "procgen-val", "procgen-test", "r2v-train", "r2v-val", "quick"}) {
    const Recipe r = ReadRecipe(std::string("scenes/recipes/") + name + ".toml");
    EXPECT_EQ(r.name, name);
  }
  const Recipe r = ReadRecipe("scenes/recipes/r2v-val.toml");
  EXPECT_EQ(r.source, "r2v");
  EXPECT_EQ(r.split, "val");
}

TEST_F(RecipeTest, BadRecipesNameTheKey) {
  auto error = [&](const std::string& text) {
    try {
      ReadRecipe(Write(dir_, "r.toml", text));
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[dataset]\nname='x'\nsource='procgen'\ncount=2\ncolour='red'\n").find("dataset: unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(error("[dataset]\nname='x'\nsource='lidar'\n").find("unknown source 'lidar'"), std::string::npos);
  EXPECT_NE(error("[dataset]\nname='x'\nsource='procgen'\ncount='two'\n").find("dataset.count: expected an integer"),
            std::string::npos);
  EXPECT_NE(error("[dataset]\nname='x'\nsource='procgen'\ncount=2\n[meshes]\n").find("unknown key 'meshes'"),
            std::string::npos);
  EXPECT_NE(error("[dataset\n").find("r.toml:"), std::string::npos);
}

TEST_F(RecipeTest, PlanSplitIsFixedAndAboutOneFifthVal) {
  EXPECT_EQ(PlanSplit("00/19/d40dccd0897e4bb77ea3309a6b99/0002.txt"), PlanSplit("00/19/d40dccd0897e4bb77ea3309a6b99/0002.txt"));
  int val = 0;
  for (int i = 0; i < 1000; ++i) val += PlanSplit("plan/" + std::to_string(i) + ".txt") == "val";
  EXPECT_GT(val, 150);
  EXPECT_LT(val, 250);
  EXPECT_EQ(Fnv1a64(""), 14695981039346656037ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);  // the published FNV-1a 64 test vector
}

TEST_F(RecipeTest, HousesTheCheckRejectsAreLeftOutAndListed) {
  Recipe r;
  r.name = "checked";
  r.source = "procgen";
  r.seed = 77;
  r.count = 2;
  r.models = false;
  BuildOptions o;
  o.cache_dir = dir_.string();
  // A first build without the check, and an episode file made from it.
  const BuildReport first = BuildDataset(r, o);
  EXPECT_EQ(first.houses, 2);
  EXPECT_TRUE(first.stale_episodes.empty());
  WriteFileAtomic((dir_ / "checked" / "episodes.jsonl.gz").string(), "made from the first build");
  o.check = [](const Layout& l, const HouseMesh& mesh) {
    EXPECT_FALSE(mesh.parts.empty());
    return l.name == "checked-1" ? std::string("furniture closes the way: unreachable rooms: kitchen#2") : std::string();
  };
  const BuildReport report = BuildDataset(r, o);
  EXPECT_EQ(report.houses, 1);
  EXPECT_EQ(report.rejected, 1);
  const fs::path folder = dir_ / "checked";
  EXPECT_TRUE(fs::exists(folder / "checked-0.glb"));
  EXPECT_FALSE(fs::exists(folder / "checked-1.glb"));  // the first build's copy is gone
  EXPECT_FALSE(fs::exists(folder / "checked-1.scene.json"));
  EXPECT_EQ(report.stale_episodes, std::vector<std::string>{(folder / "episodes.jsonl.gz").string()});
  // The same houses again: the episode file is not stale.
  EXPECT_TRUE(BuildDataset(r, o).stale_episodes.empty());
  EXPECT_EQ(ReadFile((folder / "rejected.csv").string()),
            "house,source_id,reason\nchecked-1,seed 78,furniture closes the way: unreachable rooms: kitchen#2\n");
  const std::string manifest = ReadFile((folder / "dataset.json").string());
  EXPECT_EQ(manifest.find("checked-1"), std::string::npos);
  EXPECT_NE(manifest.find("\"rejected\": 1"), std::string::npos);
}

TEST_F(RecipeTest, SameRecipeSameBytes) {
  Recipe r;
  r.name = "tiny";
  r.source = "procgen";
  r.seed = 77;
  r.count = 2;
  r.models = true;
  r.triangle_budget = 20000;
  BuildOptions a;
  a.cache_dir = (dir_ / "a").string();
  BuildOptions b;
  b.cache_dir = (dir_ / "b").string();
  const BuildReport ra = BuildDataset(r, a);
  const BuildReport rb = BuildDataset(r, b);
  EXPECT_EQ(ra.houses, 2);
  EXPECT_EQ(ra.index_hash, rb.index_hash);
  for (const char* f : {"tiny-0.glb", "tiny-0.scene.json", "tiny-1.glb", "tiny-1.layout.json", "dataset.json"}) {
    EXPECT_EQ(Fnv1a64(ReadFile((dir_ / "a" / "tiny" / f).string())), Fnv1a64(ReadFile((dir_ / "b" / "tiny" / f).string())))
        << f;
  }
  r.seed = 78;
  BuildOptions c;
  c.cache_dir = (dir_ / "c").string();
  EXPECT_NE(BuildDataset(r, c).index_hash, ra.index_hash);
}

// Numbers were cast without range checks (a count past INT_MAX wrapped) and
// NaN passed; a name could leave the cache.
TEST_F(RecipeTest, OutOfRangeNumbersAndPathsAreErrors) {
  auto error = [&](const std::string& text) {
    try {
      ReadRecipe(Write(dir_, "r.toml", text));
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("[dataset]\nname='x'\nsource='procgen'\ncount=99999999999\n").find("dataset.count: 99999999999 is too large"),
            std::string::npos);
  EXPECT_NE(error("[dataset]\nname='x'\nsource='procgen'\ncount=2\n[furnish]\ndensity=nan\n").find("furnish.density: expected a finite number"),
            std::string::npos);
  EXPECT_NE(error("[dataset]\nname='../x'\nsource='procgen'\ncount=2\n").find("dataset.name: '../x' leaves its folder"),
            std::string::npos);
}

// Bring your own houses: a folder of .layout.json files; a house without
// objects is furnished, one with objects kept as it is, a bad file named and
// skipped; the rest as for the built-in sources.
TEST_F(RecipeTest, AFolderOfLayoutsIsADataSet) {
  const std::string two_rooms = ReadFile(std::string(ZSN_SOURCE_ROOT) + "/docs/examples/my-houses/two-rooms.layout.json");
  const std::string with_bed = ReadFile(std::string(ZSN_SOURCE_ROOT) + "/docs/examples/my-houses/two-rooms-with-bed.layout.json");
  Write(dir_ / "data" / "mine", "empty.layout.json", two_rooms);
  Write(dir_ / "data" / "mine" / "more", "bed.layout.json", with_bed);
  Write(dir_ / "data" / "mine", "broken.layout.json", "{\"format\": \"zsonbench-layout\"");
  Write(dir_ / "data" / "mine", "notes.txt", "not a layout");
  Recipe r = ReadRecipe(Write(dir_, "mine.toml", "[dataset]\nname='mine'\nsource='layouts'\nplans='mine'\n[mesh]\nmodels=false\n"));
  BuildOptions o;
  o.cache_dir = (dir_ / "cache").string();
  o.data_dir = (dir_ / "data").string();
  const BuildReport report = BuildDataset(r, o);
  EXPECT_EQ(report.houses, 2);
  EXPECT_EQ(report.skipped, 1);
  const fs::path folder = dir_ / "cache" / "mine";
  const std::string csv = ReadFile((folder / "import.csv").string());
  EXPECT_NE(csv.find("broken.layout.json,error,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("empty.layout.json,imported,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("notes.txt"), std::string::npos);
  const Layout furnished = ReadLayoutFile((folder / "layouts-empty.layout.json").string());
  EXPECT_GT(furnished.objects.size(), 1u);  // the furnisher's
  const Layout kept = ReadLayoutFile((folder / "layouts-more-bed.layout.json").string());
  ASSERT_EQ(kept.objects.size(), 1u);       // its own bed, as it was
  EXPECT_EQ(kept.objects[0].category, api::ObjectCategory::kBed);
  EXPECT_EQ(kept.source_id, "more/bed.layout.json");
  EXPECT_TRUE(fs::exists(folder / "layouts-empty.scene.json"));
  EXPECT_TRUE(fs::exists(folder / "layouts-more-bed.glb"));
  // An absolute folder works as well.
  r.plans = (dir_ / "data" / "mine").string();
  o.cache_dir = (dir_ / "cache2").string();
  o.data_dir = "/nonexistent";
  EXPECT_EQ(BuildDataset(r, o).houses, 2);
}

}  // namespace
}  // namespace zsn::scenes
