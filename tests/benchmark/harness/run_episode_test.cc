#include "benchmark/harness/run_episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "agent/eam/room_classifiers.h"
#include "benchmark/harness/coverage.h"
#include "scenes/layout/layout_json.h"
#include "scenes/mesh/house_mesh.h"
#include "sim/env/env.h"

namespace zsn::bench {
namespace {

// A living room (x 0..4), an 8 m hallway 1.2 m wide (x 4..12, y 1.4..2.6)
// and a far bedroom (x 12..16): the bedroom can only be seen from the
// hallway's far half, so a stop before walking down it leaves a 16 m^2 room
// unexplored.
const char* kFarRoom = R"({
 "format": "zsonbench-layout", "version": 1,
 "name": "far_room", "source": "test", "source_id": "inline", "wall_height": 2.5,
 "rooms": [
  {"id": 0, "type": "living_room", "source_label": "living",
   "polygon": [[0.05, 0.05], [3.95, 0.05], [3.95, 3.95], [0.05, 3.95]]},
  {"id": 1, "type": "hallway", "source_label": "hall",
   "polygon": [[4.05, 1.45], [11.95, 1.45], [11.95, 2.55], [4.05, 2.55]]},
  {"id": 2, "type": "bedroom", "source_label": "bedroom",
   "polygon": [[12.05, 0.05], [15.95, 0.05], [15.95, 3.95], [12.05, 3.95]]}
 ],
 "walls": [
  {"id": 0, "a": [0, 0], "b": [4, 0], "thickness": 0.1, "exterior": true},
  {"id": 1, "a": [4, 0], "b": [4, 4], "thickness": 0.1, "exterior": true},
  {"id": 2, "a": [4, 4], "b": [0, 4], "thickness": 0.1, "exterior": true},
  {"id": 3, "a": [0, 4], "b": [0, 0], "thickness": 0.1, "exterior": true},
  {"id": 4, "a": [4, 1.4], "b": [12, 1.4], "thickness": 0.1, "exterior": true},
  {"id": 5, "a": [12, 2.6], "b": [4, 2.6], "thickness": 0.1, "exterior": true},
  {"id": 6, "a": [12, 0], "b": [16, 0], "thickness": 0.1, "exterior": true},
  {"id": 7, "a": [16, 0], "b": [16, 4], "thickness": 0.1, "exterior": true},
  {"id": 8, "a": [16, 4], "b": [12, 4], "thickness": 0.1, "exterior": true},
  {"id": 9, "a": [12, 4], "b": [12, 0], "thickness": 0.1, "exterior": true}
 ],
 "doors": [
  {"id": 0, "a": [4, 1.5], "b": [4, 2.5], "wall": 1, "rooms": [0, 1], "exterior": false, "height": 2.1},
  {"id": 1, "a": [12, 2.5], "b": [12, 1.5], "wall": 9, "rooms": [1, 2], "exterior": false, "height": 2.1},
  {"id": 2, "a": [1, 0], "b": [2, 0], "wall": 0, "rooms": [0], "exterior": true, "height": 2.1}
 ],
 "windows": [],
 "exterior_door": 2,
 "objects": []
})";

// With no target in the house the frontier agent explores until nothing is
// left: it must not stop while the far room (a reachable unexplored region far
// larger than 2 m^2) is unseen, and must then stop by itself.
TEST(RunEpisode, ExploresTheFarRoomBeforeStopping) {
  const scenes::Layout l = scenes::LayoutFromJson(nlohmann::json::parse(kFarRoom), "far_room");
  const auto scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  sim::Episode e;
  e.id = "far";
  e.start = {1.5, 2.0, M_PI};  // facing away from the hallway
  e.target = api::ObjectCategory::kToilet;
  e.d0 = 10.0;
  EpisodeSettings s;
  s.policy = "frontier";
  const EpisodeResult r = RunEpisode(scene, e, s);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.outcome.called_stop) << "ran out of steps";
  EXPECT_NE(r.stop_reason.find("frontier"), std::string::npos) << r.stop_reason;
  // It walked into the far room, and had seen nearly the whole house.
  double farthest = 0.0;
  for (const api::Pose& p : r.trajectory) farthest = std::max(farthest, p.x);
  EXPECT_GT(farthest, 12.0);
  EXPECT_GT(r.telemetry.observed_share, 0.9);
  // Telemetry adds up: every step is a forward move, a turn or the stop.
  EXPECT_EQ(r.telemetry.forward_steps + r.telemetry.turn_steps + 1, r.outcome.steps);
  EXPECT_GE(r.telemetry.policy.look_around_steps, 12);
  EXPECT_GT(r.telemetry.policy.frontiers_chosen, 0);
  EXPECT_GT(r.telemetry.policy.replans, 0);
  EXPECT_EQ(r.telemetry.policy.target_first_seen_step, -1);
  EXPECT_EQ(r.telemetry.path_after_seen, -1.0);
}

std::shared_ptr<const sim::SceneModel> FarRoomScene() {
  const scenes::Layout l = scenes::LayoutFromJson(nlohmann::json::parse(kFarRoom), "far_room");
  return sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
}

// From the living room, for a toilet the house does not hold.
sim::Episode FarRoomEpisode() {
  sim::Episode e;
  e.id = "far";
  e.start = {1.5, 2.0, 0.0};
  e.target = api::ObjectCategory::kToilet;
  e.d0 = 10.0;
  return e;
}

// A policy that keeps an EAM has its room map scored at the end and along
// the way; one that does not has none. (The house has no furniture, so no
// frame names a room: what is measured here is the plumbing.)
TEST(RunEpisode, AnEamPolicysRoomMapIsScored) {
  const auto scene = FarRoomScene();
  const sim::Episode e = FarRoomEpisode();
  EpisodeSettings s;
  s.policy = "eam-frontier";
  s.params["explore_only"] = 1;
  s.params["diffusion_every"] = 40;
  s.params["diffusion_min_gap"] = 40;
  s.params["diffusion_samples"] = 1;
  s.params["diffusion_steps"] = 2;
  s.max_steps = 120;
  s.room_score_every = 40;
  const EpisodeResult r = RunEpisode(scene, e, s);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_TRUE(r.telemetry.has_room_map);
  EXPECT_GT(r.telemetry.room.observed, 100);  // cells of 0.2 m inside the rooms
  // (SUC's values against the rooms: SucScoresTheRoomMapAgainstTheRooms.)
  EXPECT_EQ(r.telemetry.room_curve.size(), static_cast<size_t>(r.outcome.steps / 40));
  EXPECT_GT(r.parts.eam, 0.0);
  EXPECT_GE(r.telemetry.policy.eam_predictions, 2);
  s.policy = "frontier";
  s.params.clear();
  const EpisodeResult f = RunEpisode(scene, e, s);
  EXPECT_FALSE(f.telemetry.has_room_map);
  EXPECT_TRUE(f.telemetry.room_curve.empty());
  EXPECT_EQ(f.parts.eam, 0.0);
}

// A classifier of pixels that calls every frame one room type.
class EveryFrame final : public agent::eam::RoomClassifier {
 public:
  explicit EveryFrame(api::RoomType t) : t_(t) {}
  std::vector<double> Classify(const agent::eam::FrameEvidence&) const override {
    std::vector<double> p(api::kNumRoomTypes, 0.0);
    p[static_cast<int>(t_)] = 1.0;
    return p;
  }
  bool reads_pixels() const override { return true; }
  std::string name() const override { return "every-frame"; }

 private:
  api::RoomType t_;
};

// SUC scores the room map against the house's rooms: calling every frame a
// kitchen (the house has none) scores 0, calling it the living room, where
// the robot starts and looks around, scores the living room's cells, and no
// more than the share of the observed cells that lie in it.
TEST(RunEpisode, SucScoresTheRoomMapAgainstTheRooms) {
  for (const auto& [name, type] : {std::pair<std::string, api::RoomType>{"every-frame-kitchen", api::RoomType::kKitchen},
                                   {"every-frame-living-room", api::RoomType::kLivingRoom}}) {
    if (!agent::eam::RoomClassifiers().Find(name)) {
      agent::eam::RoomClassifiers().Add({name, "a test's", {}, [type = type](const api::Params&) {
                                           return std::shared_ptr<const agent::eam::RoomClassifier>(
                                               std::make_shared<EveryFrame>(type));
                                         }});
    }
  }
  const auto scene = FarRoomScene();
  const sim::Episode e = FarRoomEpisode();
  EpisodeSettings s;
  s.policy = "eam-frontier";
  s.params = {{"explore_only", 1}, {"diffusion", 0}};
  s.max_steps = 60;
  s.params["room_classifier"] = "every-frame-kitchen";
  const EpisodeResult kitchen = RunEpisode(scene, e, s);
  s.params["room_classifier"] = "every-frame-living-room";
  const EpisodeResult living = RunEpisode(scene, e, s);
  ASSERT_TRUE(kitchen.failure.empty() && living.failure.empty()) << kitchen.failure << living.failure;
  EXPECT_EQ(kitchen.telemetry.room.observed_correct, 0);
  EXPECT_EQ(kitchen.telemetry.room.suc, 0.0);
  EXPECT_GT(living.telemetry.room.observed_correct, 50);
  EXPECT_GT(living.telemetry.room.suc, 0.3);
  EXPECT_LT(living.telemetry.room.suc, 1.0) << "the hallway's cells seen from the living room are typed wrong or not at all";
}

// d0 is the grid's when the episode runs, not the episode file's (made by
// another build, or edited): a bed in the far bedroom, the file saying 99 m.
// From (1.0, 3.2) in the living room the way runs to the door (x 4, y 1.5-2.5)
// and down the hallway: longer than the straight line to the nearest view
// point, shorter than that line plus a metre.
TEST(RunEpisode, TheStartDistanceIsTheGridsNotTheFiles) {
  scenes::Layout l = scenes::LayoutFromJson(nlohmann::json::parse(kFarRoom), "far_room");
  scenes::ObjectInstance bed;
  bed.id = 1;
  bed.category = api::ObjectCategory::kBed;
  bed.room = 2;
  bed.position = scenes::Vec3(14.8, 2.0, 0.0);
  bed.size = scenes::Vec3(1.6, 2.0, 0.5);
  bed.mesh = "box";
  l.objects.push_back(bed);
  const auto scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  sim::Episode e;
  e.id = "far-bed";
  e.start = {1.0, 3.2, 0.0};
  e.target = api::ObjectCategory::kBed;
  e.d0 = 99.0;
  EpisodeSettings s;
  s.policy = "frontier";
  s.max_steps = 1;
  const EpisodeResult r = RunEpisode(scene, e, s);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  const sim::NavGrid& nav = scene->nav();
  EXPECT_DOUBLE_EQ(r.outcome.d0, nav.GeodesicToCategory(1.0, 3.2, api::ObjectCategory::kBed));
  double straight = std::numeric_limits<double>::infinity();
  for (const cv::Point& c : nav.ViewPoints(1)) {
    const scenes::Vec2 p = nav.spec().Center(c.x, c.y);
    straight = std::min(straight, std::hypot(1.0 - p.x(), 3.2 - p.y()));
  }
  ASSERT_TRUE(std::isfinite(straight));
  EXPECT_GT(r.outcome.d0, straight + 0.01);
  EXPECT_LT(r.outcome.d0, straight + 1.0);
  EXPECT_LT(r.outcome.d0, 15.0);
}

// Coverage: one frame facing down the hallway from its west end sees the
// hallway's near part and nothing of the living room behind the camera.
TEST(CoverageTracker, CountsWhatOneFrameSees) {
  const scenes::Layout l = scenes::LayoutFromJson(nlohmann::json::parse(kFarRoom), "far_room");
  const auto scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  sim::Env env(scene, {});
  sim::Episode e;
  e.start = {4.5, 2.0, 0.0};  // in the hallway, facing east
  const api::Observation o = env.Reset(e);
  CoverageTracker c(scene->nav());
  EXPECT_EQ(c.observed_share(), 0.0);
  c.Add(o, api::SensorSpec{});
  const scenes::GridSpec& g = scene->nav().spec();
  auto seen = [&](double x, double y) { return c.seen().at<uint8_t>(g.ToCell(scenes::Vec2(x, y))) != 0; };
  EXPECT_TRUE(seen(6.0, 2.0));   // 1.5 m ahead
  EXPECT_TRUE(seen(9.0, 2.0));   // 4.5 m ahead
  EXPECT_FALSE(seen(2.0, 2.0));  // behind, in the living room
  EXPECT_FALSE(seen(14.0, 3.5)); // the far room
  EXPECT_GT(c.observed_share(), 0.05);
  EXPECT_LT(c.observed_share(), 0.3);
}

}  // namespace
}  // namespace zsn::bench
