#include "sim/env/habitat_episodes.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "scenes/furnish/furnisher.h"
#include "scenes/mesh/house_mesh.h"
#include "scenes/procgen/house_generator.h"
#include "core/error.h"
#include "sim/env/scene_model.h"

namespace zsn::sim {
namespace {

std::vector<Episode> SomeEpisodes() {
  std::vector<Episode> all;
  for (uint64_t seed : {3, 4}) {
    scenes::Layout l = scenes::GenerateHouse(seed);
    scenes::Furnish(l, seed);
    const auto scene = SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
    EpisodeSpec spec;
    spec.per_scene = 4;
    spec.seed = 5;
    auto eps = MakeEpisodes(*scene, "house-" + std::to_string(seed) + ".scene.json", spec);
    all.insert(all.end(), eps.begin(), eps.end());
  }
  return all;
}

// The conversion, by hand: plan (x, y) is Habitat's [x, 0, -y]; facing +y in
// the plan (yaw pi/2) is facing -z in Habitat, its zero rotation.
TEST(HabitatEpisodes, CoordinatesFollowTheDocumentedConversion) {
  Episode e;
  e.id = "e0";
  e.scene = "h.scene.json";
  e.start = {1.5, 2.0, M_PI / 2};
  e.target = api::ObjectCategory::kToilet;
  e.goals.push_back({7, 3.0, -1.0, {{2.5, -1.0}}});
  e.d0 = 4.25;
  const nlohmann::json j = nlohmann::json::parse(HabitatEpisodesJson({e}, "procgen-val/"));
  const nlohmann::json& h = j.at("episodes").at(0);
  EXPECT_EQ(h.at("scene_id"), "procgen-val/h.glb");
  EXPECT_EQ(h.at("start_position"), nlohmann::json({1.5, 0.0, -2.0}));
  const auto q = h.at("start_rotation").get<std::vector<double>>();
  EXPECT_NEAR(q[1], 0.0, 1e-12);
  EXPECT_NEAR(q[3], 1.0, 1e-12);
  EXPECT_EQ(h.at("object_category"), "toilet");
  EXPECT_DOUBLE_EQ(h.at("info").at("geodesic_distance").get<double>(), 4.25);
  const nlohmann::json& goal = j.at("goals_by_category").at("h.glb_toilet").at(0);
  EXPECT_EQ(goal.at("object_id"), 7);
  EXPECT_EQ(goal.at("position"), nlohmann::json({3.0, 0.0, 1.0}));
  EXPECT_EQ(goal.at("view_points").at(0).at("agent_state").at("position"), nlohmann::json({2.5, 0.0, 1.0}));
  // Facing +x (yaw 0) is a quarter turn clockwise about +y from -z: angle -pi/2.
  e.start.yaw = 0.0;
  const auto q0 = nlohmann::json::parse(HabitatEpisodesJson({e})).at("episodes").at(0).at("start_rotation").get<std::vector<double>>();
  EXPECT_NEAR(q0[1], std::sin(-M_PI / 4), 1e-12);
  EXPECT_NEAR(q0[3], std::cos(-M_PI / 4), 1e-12);
}

TEST(HabitatEpisodes, RoundTripsThroughAFile) {
  const std::vector<Episode> eps = SomeEpisodes();
  ASSERT_EQ(eps.size(), 8u);
  const auto path = std::filesystem::temp_directory_path() / ("zsn_habitat_" + std::to_string(::getpid()) + ".json.gz");
  WriteHabitatEpisodes(path.string(), eps, "scenes/");
  const std::vector<Episode> back = ReadHabitatEpisodes(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), eps.size());
  for (size_t i = 0; i < eps.size(); ++i) {
    const Episode &a = eps[i], &b = back[i];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.scene, a.scene);
    EXPECT_NEAR(b.start.x, a.start.x, 1e-12);
    EXPECT_NEAR(b.start.y, a.start.y, 1e-12);
    EXPECT_NEAR(std::remainder(b.start.yaw - a.start.yaw, 2 * M_PI), 0.0, 1e-9);
    EXPECT_EQ(b.target, a.target);
    EXPECT_DOUBLE_EQ(b.d0, a.d0);
    EXPECT_EQ(b.start_room, a.start_room);
    ASSERT_EQ(b.goals.size(), a.goals.size());
    for (size_t g = 0; g < a.goals.size(); ++g) {
      EXPECT_EQ(b.goals[g].instance_id, a.goals[g].instance_id);
      EXPECT_DOUBLE_EQ(b.goals[g].x, a.goals[g].x);
      EXPECT_DOUBLE_EQ(b.goals[g].y, a.goals[g].y);
      EXPECT_EQ(b.goals[g].view_points, a.goals[g].view_points);
    }
  }
  // And into zsonbench's own format, line for line as the original.
  for (size_t i = 0; i < eps.size(); ++i) {
    Episode a = eps[i];
    a.start = back[i].start;  // the yaw's last bits
    EXPECT_EQ(EpisodeToJsonLine(back[i]), EpisodeToJsonLine(a));
  }
}

TEST(HabitatEpisodes, BadDatasetsNameTheEpisode) {
  auto message = [](const std::string& text) {
    try {
      ParseHabitatEpisodes(text, "d.json");
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string start = R"({"episodes": [{"episode_id": "7", "scene_id": "a/h.glb", "start_position": [0, 0, 0], )";
  EXPECT_NE(message(start + R"("start_rotation": [0, 0, 0, 1], "object_category": "toilet"}], "goals_by_category": {}})")
                .find("d.json: episodes[0] (7): goals_by_category has no 'h.glb_toilet'"),
            std::string::npos);
  EXPECT_NE(message(start + R"("start_rotation": [0, 0, 0, 1], "object_category": "unicorn"}]})").find("unknown category 'unicorn'"),
            std::string::npos);
  EXPECT_NE(message(start + R"("start_rotation": [0.7, 0, 0, 0.7], "object_category": "toilet"}]})").find("not a turn about +y"),
            std::string::npos);
  EXPECT_NE(message(R"({"episodes": 3})").find("an 'episodes' array"), std::string::npos);
  EXPECT_NE(message("[1").find("not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace zsn::sim
