// The privileged channel's ground truth and an episode's context, on a
// hand-made house of three rooms in a row.
#include "benchmark/harness/oracles.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "benchmark/harness/run_episode.h"
#include "scenes/layout/layout_json.h"
#include "scenes/mesh/house_mesh.h"
#include "core/error.h"

namespace zsn::bench {
namespace {

// Three 4 x 4 m rooms west to east: a bedroom (x 0..4), a hallway (4..8), a
// bathroom (8..12), doors 1 m wide between them; a toilet in the bathroom and
// a second toilet far outside the house (no cell sees it).
const char* kHouse = R"({
 "format": "zsonbench-layout", "version": 1,
 "name": "row", "source": "test", "source_id": "inline", "wall_height": 2.5,
 "rooms": [
  {"id": 0, "type": "bedroom", "source_label": "bed", "polygon": [[0.05, 0.05], [3.95, 0.05], [3.95, 3.95], [0.05, 3.95]]},
  {"id": 1, "type": "hallway", "source_label": "hall", "polygon": [[4.05, 0.05], [7.95, 0.05], [7.95, 3.95], [4.05, 3.95]]},
  {"id": 2, "type": "bathroom", "source_label": "bath", "polygon": [[8.05, 0.05], [11.95, 0.05], [11.95, 3.95], [8.05, 3.95]]}],
 "walls": [
  {"id": 0, "a": [0, 0], "b": [12, 0], "thickness": 0.1, "exterior": true},
  {"id": 1, "a": [12, 0], "b": [12, 4], "thickness": 0.1, "exterior": true},
  {"id": 2, "a": [12, 4], "b": [0, 4], "thickness": 0.1, "exterior": true},
  {"id": 3, "a": [0, 4], "b": [0, 0], "thickness": 0.1, "exterior": true},
  {"id": 4, "a": [4, 0], "b": [4, 4], "thickness": 0.1, "exterior": false},
  {"id": 5, "a": [8, 0], "b": [8, 4], "thickness": 0.1, "exterior": false}],
 "doors": [
  {"id": 0, "a": [4, 1.5], "b": [4, 2.5], "wall": 4, "rooms": [0, 1], "exterior": false, "height": 2.1},
  {"id": 1, "a": [8, 1.5], "b": [8, 2.5], "wall": 5, "rooms": [1, 2], "exterior": false, "height": 2.1}],
 "windows": [], "exterior_door": -1,
 "objects": [
  {"id": 1, "category": "toilet", "asset": "toilet", "room": 2, "position": [11.5, 2.0, 0.0], "yaw": 1.5707963,
   "size": [0.4, 0.6, 0.8], "placement": "wall", "mesh": "box"},
  {"id": 2, "category": "toilet", "asset": "toilet", "room": -1, "position": [30.0, 30.0, 0.0], "yaw": 0.0,
   "size": [0.4, 0.6, 0.8], "placement": "middle", "mesh": "box"}]
})";

std::shared_ptr<const sim::SceneModel> Scene() {
  const scenes::Layout l = scenes::LayoutFromJson(nlohmann::json::parse(kHouse), "row");
  return sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
}

sim::Episode At(double x, double y) {
  sim::Episode e;
  e.id = "row:0";
  e.scene = "row.scene.json";
  e.start = {x, y, 0.0};
  e.target = api::ObjectCategory::kToilet;
  return e;
}

TEST(Oracles, TheRoomOraclesReadTheScenesRoomRaster) {
  const auto scene = Scene();
  const agent::Privileged all = PrivilegedTruth({"rooms"}, *scene);
  EXPECT_EQ(all.rooms, agent::Privileged::Rooms::kAll);
  ASSERT_TRUE(all.room_at);
  EXPECT_EQ(all.room_at({2.0, 2.0}), static_cast<int>(api::RoomType::kBedroom));
  EXPECT_EQ(all.room_at({6.0, 1.0}), static_cast<int>(api::RoomType::kHallway));
  EXPECT_EQ(all.room_at({10.0, 3.0}), static_cast<int>(api::RoomType::kBathroom));
  EXPECT_EQ(all.room_at({40.0, 40.0}), -1);  // off the grid
  EXPECT_EQ(PrivilegedTruth({"seen-rooms"}, *scene).rooms, agent::Privileged::Rooms::kSeen);
  EXPECT_EQ(PrivilegedTruth({"unseen-rooms"}, *scene).rooms, agent::Privileged::Rooms::kUnseen);
  // The detector oracle is the simulator's (the ideal detector): nothing for the policy.
  const agent::Privileged none = PrivilegedTruth({"detector"}, *scene);
  EXPECT_EQ(none.rooms, agent::Privileged::Rooms::kNone);
  EXPECT_FALSE(none.room_at);
  EXPECT_EQ(OracleText({"detector", "rooms"}), "detector+rooms");
  EXPECT_THROW(CheckOracles({"walls"}, "x"), FormatError);
  EXPECT_THROW(CheckOracles({"rooms", "seen-rooms"}, "x"), FormatError);
  EXPECT_THROW(CheckOracles({"seen-rooms", "unseen-rooms"}, "x"), FormatError);
  EXPECT_NO_THROW(CheckOracles({"detector", "seen-rooms"}, "x"));
}

TEST(Oracles, AnEpisodesContextOnTheDoorGraph) {
  const auto scene = Scene();
  const EpisodeContext far = DescribeEpisode(*scene, At(2.0, 2.0));
  EXPECT_EQ(far.house_rooms, 3);
  EXPECT_EQ(far.target_instances, 1);  // the toilet outside is seen from nowhere
  EXPECT_EQ(far.rooms_to_target, 2);   // bedroom -> hallway -> bathroom
  EXPECT_EQ(DescribeEpisode(*scene, At(6.0, 2.0)).rooms_to_target, 1);
  EXPECT_EQ(DescribeEpisode(*scene, At(10.0, 2.0)).rooms_to_target, 0);
  EXPECT_EQ(DescribeEpisode(*scene, At(-5.0, 2.0)).rooms_to_target, -1);  // in no room
}

// The channel end to end: a policy without a room map refuses the room
// oracle (the row fails, it does not run unprivileged), and an EAM policy
// given it scores SUC 1 on what it saw (its room layer is the truth there),
// which it does not without it.
TEST(Oracles, OnlyAGrantedPolicyGetsTheTruth) {
  const auto scene = Scene();
  const sim::Episode e = At(2.0, 2.0);
  EpisodeSettings s;
  s.max_steps = 20;
  s.policy = "frontier";
  s.oracles = {"rooms"};
  const EpisodeResult refused = RunEpisode(scene, e, s);
  EXPECT_NE(refused.failure.find("cannot take the room oracle"), std::string::npos);

  s.policy = "eam-frontier";
  s.params = {{"diffusion", 0}};
  s.oracles = {"seen-rooms"};
  const EpisodeResult truth = RunEpisode(scene, e, s);
  ASSERT_TRUE(truth.failure.empty()) << truth.failure;
  ASSERT_TRUE(truth.telemetry.has_room_map);
  EXPECT_DOUBLE_EQ(truth.telemetry.room.suc, 1.0);
  EXPECT_EQ(truth.context.rooms_to_target, 2);

  s.oracles.clear();
  const EpisodeResult own = RunEpisode(scene, e, s);
  ASSERT_TRUE(own.failure.empty()) << own.failure;
  EXPECT_LT(own.telemetry.room.suc, 1.0);  // an empty bedroom: nothing names it

  // The truth on the unseen cells only: the seen ones keep the agent's own
  // types (its SUC), every predicted cell is right.
  s.oracles = {"unseen-rooms"};
  const EpisodeResult inpainted = RunEpisode(scene, e, s);
  ASSERT_TRUE(inpainted.failure.empty()) << inpainted.failure;
  EXPECT_DOUBLE_EQ(inpainted.telemetry.room.suc, own.telemetry.room.suc);
  EXPECT_GT(inpainted.telemetry.room.predicted, 0);
  EXPECT_DOUBLE_EQ(inpainted.telemetry.room.predicted_precision, 1.0);
  EXPECT_EQ(own.telemetry.room.predicted, 0);  // diffusion off: nothing predicted of its own
}

// Rooms entered before the target's: the bedroom counts, the hallway (a
// passage) and the start's room do not, and counting stops at the bathroom.
TEST(EpisodeContext, RoomsEnteredBeforeTheTargetsRoom) {
  const auto scene = Scene();
  auto poses = [](std::vector<std::pair<double, double>> at) {
    std::vector<api::Pose> out;
    for (const auto& [x, y] : at) out.push_back({x, y, 0.0});
    return out;
  };
  // From the hallway: into the bedroom, back, to the bathroom, then the bedroom again (after: not counted).
  EXPECT_EQ(RoomsBeforeTarget(*scene, At(6, 2), poses({{6, 2}, {2, 2}, {3, 2}, {6, 2}, {10, 2}, {2, 2}})), 1);
  // Straight to the bathroom.
  EXPECT_EQ(RoomsBeforeTarget(*scene, At(6, 2), poses({{6, 2}, {10, 2}})), 0);
  // From the bedroom (the start's room) through the hallway.
  EXPECT_EQ(RoomsBeforeTarget(*scene, At(2, 2), poses({{2, 2}, {6, 2}, {10, 2}})), 0);
  // Never reaching it: every room entered counts, to the end.
  EXPECT_EQ(RoomsBeforeTarget(*scene, At(6, 2), poses({{6, 2}, {2, 2}})), 1);
  // Starting in the target's room: 0; starting outside every room: unknown.
  EXPECT_EQ(RoomsBeforeTarget(*scene, At(10, 2), poses({{10, 2}, {2, 2}})), 0);
  EXPECT_EQ(RoomsBeforeTarget(*scene, At(20, 20), poses({{20, 20}})), -1);
  // No room holds the target (no bed in this house): unknown.
  sim::Episode bed = At(6, 2);
  bed.target = api::ObjectCategory::kBed;
  EXPECT_EQ(RoomsBeforeTarget(*scene, bed, poses({{6, 2}, {2, 2}})), -1);
}

// Where each goal led: into the bathroom (the target's room) before the next
// goal or not; a goal chosen in the bathroom, or at a step the trajectory
// does not have, has no outcome.
TEST(EpisodeContext, AGoalLedToTheTargetsRoomWhenTheRobotStoodInItBeforeTheNext) {
  const auto scene = Scene();
  std::vector<api::Pose> poses;
  // Steps 0-2 hallway, 3-4 bedroom, 5 hallway, 6-7 bathroom.
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{6, 2}, {6, 2}, {6, 2}, {2, 2}, {2, 2}, {6, 2}, {10, 2}, {10, 2}}) {
    poses.push_back({x, y, 0.0});
  }
  // Goal 0 (step 0) gave way to goal 1 (step 4) before the bathroom; goal 1
  // led there (step 6); goal 2 was chosen in it; goal 3's step is past the end.
  const std::vector<agent::GoalChoice> goals = {{0, 0.1}, {4, 0.5}, {7, 0.9}, {20, 0.2}};
  EXPECT_EQ(GoalsLedToTarget(*scene, At(6, 2), poses, goals), (std::vector<int>{0, 1, -1, -1}));
  // The last goal runs to the episode's end.
  EXPECT_EQ(GoalsLedToTarget(*scene, At(6, 2), poses, {{1, 0.3}}), (std::vector<int>{1}));
  // Chosen in the hallway the step before the bathroom: led (the window starts after its step).
  EXPECT_EQ(GoalsLedToTarget(*scene, At(6, 2), poses, {{5, 0.3}}), (std::vector<int>{1}));
  // Replaced at its own step (never followed), or chosen at the last step: unknown.
  EXPECT_EQ(GoalsLedToTarget(*scene, At(6, 2), poses, {{1, 0.3}, {1, 0.4}}), (std::vector<int>{-1, 1}));
  const std::vector<api::Pose> head(poses.begin(), poses.begin() + 6);  // ends in the hallway, step 5
  EXPECT_EQ(GoalsLedToTarget(*scene, At(6, 2), head, {{5, 0.3}}), (std::vector<int>{-1}));
  // No room holds the target: nothing is known.
  sim::Episode bed = At(6, 2);
  bed.target = api::ObjectCategory::kBed;
  EXPECT_EQ(GoalsLedToTarget(*scene, bed, poses, goals), (std::vector<int>(4, -1)));
}

}  // namespace
}  // namespace zsn::bench
