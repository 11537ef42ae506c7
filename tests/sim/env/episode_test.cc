#include "sim/env/episode.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/furnish/furnisher.h"
#include "scenes/layout/file_io.h"
#include "scenes/procgen/house_generator.h"
#include "core/error.h"
#include "sim/env/scene_model.h"

namespace zsn::sim {
namespace {

std::shared_ptr<const SceneModel> House(uint64_t seed) {
  scenes::Layout l = scenes::GenerateHouse(seed);
  scenes::Furnish(l, seed);
  return SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
}

TEST(Episodes, StartsAreNavigableAndD0Matches) {
  const auto scene = House(3);
  EpisodeSpec spec;
  spec.per_scene = 8;
  spec.seed = 5;
  const auto eps = MakeEpisodes(*scene, "h.scene.json", spec);
  ASSERT_EQ(eps.size(), 8u);
  for (const Episode& e : eps) {
    EXPECT_TRUE(scene->nav().Navigable(e.start.x, e.start.y));
    EXPECT_NEAR(e.d0, scene->nav().GeodesicToCategory(e.start.x, e.start.y, e.target), 1e-6);
    EXPECT_GE(e.d0, spec.min_d0);
    ASSERT_FALSE(e.goals.empty());
    for (const GoalInstance& g : e.goals) {
      EXPECT_EQ(scene->CategoryOf(g.instance_id), e.target);
      EXPECT_FALSE(g.view_points.empty());
    }
    const auto& hm3d = api::Hm3dTargets();
    EXPECT_NE(std::find(hm3d.begin(), hm3d.end(), e.target), hm3d.end());
  }
}

TEST(Episodes, LongRangeBounds) {
  const auto scene = House(1001);
  EpisodeSpec spec;
  spec.per_scene = 4;
  spec.min_d0 = 8.0;
  spec.max_d0 = 30.0;
  for (const Episode& e : MakeEpisodes(*scene, "h", spec)) {
    EXPECT_GE(e.d0, 8.0);
    EXPECT_LE(e.d0, 30.0);
  }
}

TEST(Episodes, SameSeedSameFileBytes) {
  const auto scene = House(3);
  EpisodeSpec spec;
  spec.per_scene = 5;
  spec.seed = 9;
  const auto dir = std::filesystem::temp_directory_path() / ("zsn_episodes_" + std::to_string(::getpid()));
  WriteEpisodes((dir / "a.jsonl.gz").string(), MakeEpisodes(*scene, "h", spec));
  WriteEpisodes((dir / "b.jsonl.gz").string(), MakeEpisodes(*scene, "h", spec));
  EXPECT_EQ(scenes::ReadFile((dir / "a.jsonl.gz").string()), scenes::ReadFile((dir / "b.jsonl.gz").string()));
  const auto back = ReadEpisodes((dir / "a.jsonl.gz").string());
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(EpisodeToJsonLine(back[2]), EpisodeToJsonLine(MakeEpisodes(*scene, "h", spec)[2]));
  spec.seed = 10;
  EXPECT_NE(EpisodeToJsonLine(MakeEpisodes(*scene, "h", spec)[0]), EpisodeToJsonLine(back[0]));
  std::filesystem::remove_all(dir);
}

TEST(Episodes, MalformedLinesNameTheLine) {
  EXPECT_THROW(EpisodeFromJsonLine("{\"episode_id\": 3}", "e.jsonl.gz:4"), FormatError);
  try {
    EpisodeFromJsonLine(R"({"episode_id":"a","scene":"s","start":{"x":0,"y":0,"yaw":0},"target":"unicorn","goals":[],"d0":1,"start_room":""})",
                        "e.jsonl.gz:4");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("e.jsonl.gz:4: target: unknown object category 'unicorn'"), std::string::npos);
  }
}

// Episode files were decompressed with no limit (a gzip bomb filled memory),
// and an episode could name a scene anywhere on disk.
TEST(Episodes, BadFilesAreNamedErrors) {
  const auto dir = std::filesystem::temp_directory_path() / ("zsn_episodes_bad_" + std::to_string(::getpid()));
  Episode e;
  e.id = "a";
  e.scene = "h.scene.json";
  e.target = api::ObjectCategory::kToilet;
  std::vector<Episode> many(200, e);
  WriteEpisodes((dir / "many.jsonl.gz").string(), many);
  const std::string gz = scenes::ReadFile((dir / "many.jsonl.gz").string());
  EXPECT_EQ(ParseEpisodes(gz, "many").size(), 200u);
  auto message = [](const std::string& bytes, size_t cap) {
    try {
      ParseEpisodes(bytes, "e.jsonl.gz", cap);
    } catch (const FormatError& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(gz, 4096).find("e.jsonl.gz: decompresses to more than"), std::string::npos);
  EXPECT_NE(message(gz.substr(0, gz.size() / 2), kMaxEpisodeText).find("cut short"), std::string::npos);
  EXPECT_NE(message("plain text", kMaxEpisodeText).find("not a readable gzip"), std::string::npos);
  EXPECT_NE(message("", kMaxEpisodeText).find("empty"), std::string::npos);
  for (const char* scene : {"../../etc/h.scene.json", "/etc/h.scene.json"}) {
    e.scene = scene;
    try {
      EpisodeFromJsonLine(EpisodeToJsonLine(e), "e.jsonl.gz:1");
      FAIL() << scene;
    } catch (const FormatError& err) {
      EXPECT_NE(std::string(err.what()).find("e.jsonl.gz:1: scene:"), std::string::npos) << err.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace zsn::sim
