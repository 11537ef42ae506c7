#include "sim/env/env.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/scenes/fixtures.h"

namespace zsn::sim {
namespace {

std::shared_ptr<const SceneModel> TwoRooms() {
  const scenes::Layout l = scenes::testing::TwoRooms();
  return SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
}

Episode At(double x, double y, double yaw) {
  Episode e;
  e.id = "test:0";
  e.start = {x, y, yaw};
  e.target = api::ObjectCategory::kBed;
  return e;
}

TEST(Env, ResetAndStepFollowTheConventions) {
  Env env(TwoRooms(), {});
  api::Observation o = env.Reset(At(6.0, 1.5, M_PI));
  EXPECT_EQ(o.step, 0);
  EXPECT_EQ(o.rgb.width, 160);
  EXPECT_EQ(o.depth.height, 120);
  EXPECT_DOUBLE_EQ(o.pose.x, 6.0);
  o = env.Step(api::Action::kMoveForward);
  EXPECT_EQ(o.step, 1);
  EXPECT_FALSE(o.collided);
  EXPECT_NEAR(o.pose.x, 5.75, 0.01);
  EXPECT_NEAR(env.path_length(), 0.25, 0.01);
  o = env.Step(api::Action::kTurnLeft);
  EXPECT_NEAR(o.pose.yaw, -M_PI + M_PI / 6, 0.02);
  o = env.Step(api::Action::kStop);
  EXPECT_TRUE(env.done());
  EXPECT_TRUE(env.called_stop());
  EXPECT_EQ(env.trajectory().size(), 3u);
  EXPECT_THROW(env.Step(api::Action::kMoveForward), Error);
}

TEST(Env, CollisionsAreReported) {
  Env env(TwoRooms(), {});
  env.Reset(At(7.4, 1.5, 0.0));
  api::Observation o = env.Step(api::Action::kMoveForward);
  o = env.Step(api::Action::kMoveForward);
  EXPECT_TRUE(o.collided);
  EXPECT_EQ(env.collisions(), 1);
}

TEST(Env, TheStepBudgetEndsTheEpisode) {
  EnvConfig c;
  c.max_steps = 3;
  Env env(TwoRooms(), c);
  env.Reset(At(6.0, 1.5, 0.0));
  env.Step(api::Action::kTurnLeft);
  env.Step(api::Action::kTurnLeft);
  EXPECT_FALSE(env.done());
  env.Step(api::Action::kTurnLeft);
  EXPECT_TRUE(env.done());
  EXPECT_FALSE(env.called_stop());
}

// A worker's renderer cache: the second episode in the house takes the first
// one's renderer and sees what a fresh Env sees, byte for byte; another
// house, or another sensor, gets a new renderer.
TEST(Env, ARendererKeptBetweenEpisodesGivesTheSameImages) {
  const auto house = TwoRooms();
  const std::string walk = "FFLFFRFFFLLF";
  struct Seen {
    api::Observation observation;
    api::Image<uint32_t> instance;
  };
  auto drive = [&](Env& env, const Episode& e) {
    std::vector<Seen> seen{{env.Reset(e), env.instance()}};
    for (char a : walk) {
      api::Observation o = env.Step(*api::ActionFromLetter(a));
      seen.push_back({std::move(o), env.instance()});
    }
    return seen;
  };
  RendererCache cache;
  { Env first(house, {}, &cache); drive(first, At(6.0, 1.5, M_PI)); }
  EXPECT_EQ(cache.made(), 1u);
  std::vector<Seen> kept, fresh;
  { Env second(house, {}, &cache); kept = drive(second, At(3.1, 1.5, M_PI)); }
  EXPECT_EQ(cache.made(), 1u);  // the same renderer
  { Env alone(house, {}); fresh = drive(alone, At(3.1, 1.5, M_PI)); }
  ASSERT_EQ(kept.size(), fresh.size());
  for (size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].observation.rgb.data, fresh[i].observation.rgb.data) << i;
    EXPECT_EQ(kept[i].observation.depth.data, fresh[i].observation.depth.data) << i;
    EXPECT_EQ(kept[i].instance.data, fresh[i].instance.data) << i;
    EXPECT_FALSE(kept[i].instance.data.empty()) << i;
  }
  { Env other(TwoRooms(), {}, &cache); }  // another house (the same plan, another SceneModel)
  EXPECT_EQ(cache.made(), 2u);
  EnvConfig big;
  big.sensor = api::SensorSpec::Habitat();
  { Env wide(house, big, &cache); EXPECT_EQ(wide.Reset(At(6.0, 1.5, M_PI)).rgb.width, 640); }
  EXPECT_EQ(cache.made(), 3u);
}

TEST(Env, BadInputIsAnError) {
  Env env(TwoRooms(), {});
  try {
    env.Reset(At(1.0, 1.5, 0.0));  // on the bed
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not on the navigable area"), std::string::npos);
  }
  env.Reset(At(6.0, 1.5, 0.0));
  EXPECT_THROW(env.Step(static_cast<api::Action>(7)), Error);
}

}  // namespace
}  // namespace zsn::sim
