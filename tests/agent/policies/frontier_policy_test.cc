#include "agent/policies/frontier_policy.h"

#include <gtest/gtest.h>

#include "benchmark/metrics/metrics.h"
#include "scenes/furnish/furnisher.h"
#include "scenes/procgen/house_generator.h"
#include "core/error.h"
#include "sim/env/env.h"
#include "tests/scenes/fixtures.h"

namespace zsn::agent {
namespace {

struct EpisodeRun {
  bench::EpisodeMetrics metrics;
  int steps = 0;
  std::string reason;
};

EpisodeRun Episode(const std::shared_ptr<const sim::SceneModel>& scene, const std::string& policy, api::Pose start,
            api::ObjectCategory target, uint64_t seed) {
  sim::Env env(scene, {});
  sim::Episode e;
  e.id = "t";
  e.start = start;
  e.target = target;
  api::Observation o = env.Reset(e);
  auto p = PolicyRegistry::Default().Make(policy, {});
  Task task;
  task.target = target;
  task.seed = seed;
  p->Reset(task, o);
  while (!env.done()) o = env.Step(p->Act(o));
  bench::EpisodeOutcome out;
  out.called_stop = env.called_stop();
  out.d0 = scene->nav().GeodesicToCategory(start.x, start.y, target);
  out.final_distance = scene->nav().GeodesicToCategory(o.pose.x, o.pose.y, target);
  out.path_length = env.path_length();
  out.steps = env.steps();
  return {bench::ComputeMetrics(out), env.steps(), p->stop_reason()};
}

TEST(FrontierPolicy, FindsTheBedThroughTheDoor) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  const auto scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  const EpisodeRun r = Episode(scene, "frontier", {6.5, 2.0, 0.0}, api::ObjectCategory::kBed, 1);
  EXPECT_TRUE(r.metrics.success) << "stopped: " << r.reason << " after " << r.steps << " steps, dtg " << r.metrics.dtg;
  EXPECT_LT(r.steps, 200);
  EXPECT_GT(r.metrics.spl, 0.3);
}

TEST(FrontierPolicy, SameSeedSameEpisode) {
  scenes::Layout l = scenes::GenerateHouse(12);
  scenes::Furnish(l, 12);
  const auto scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  std::vector<cv::Point> cells;
  cv::findNonZero(scene->nav().navigable(), cells);
  const scenes::Vec2 p = scene->nav().spec().Center(cells[cells.size() / 3].x, cells[cells.size() / 3].y);
  for (const char* policy : {"frontier", "random"}) {
    const EpisodeRun a = Episode(scene, policy, {p.x(), p.y(), 0.3}, api::ObjectCategory::kBed, 5);
    const EpisodeRun b = Episode(scene, policy, {p.x(), p.y(), 0.3}, api::ObjectCategory::kBed, 5);
    EXPECT_EQ(a.steps, b.steps) << policy;
    EXPECT_EQ(a.metrics.dtg, b.metrics.dtg) << policy;
  }
}

TEST(PolicyRegistry, ListsAndChecksParameters) {
  const PolicyRegistry& r = PolicyRegistry::Default();
  ASSERT_NE(r.Find("frontier"), nullptr);
  ASSERT_NE(r.Find("random"), nullptr);
  EXPECT_FALSE(r.Find("frontier")->params.empty());
  EXPECT_THROW(r.Make("teleport", {}), Error);
  try {
    r.Make("frontier", {{"warp_speed", 9}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("policy 'frontier' has no parameter 'warp_speed'"), std::string::npos);
  }
  EXPECT_NE(r.Make("random", {{"stop_distance", 0.4}}), nullptr);
  EXPECT_THROW(r.Make("frontier", {{"stop_distance", "near"}}), Error);  // a text for a number
}

// Parameters may be texts (model folders, backend names): the kind is the
// default's, checked by Make; TextParam reads them.
TEST(PolicyRegistry, TextParameters) {
  PolicyRegistry r;
  std::string seen;
  const std::vector<ParamSpec> specs = {{"model", "agent/sbert/models/finetuned", "a model folder"},
                                        {"alpha", 0.5, "a number"}};
  r.Add({"texty", "a test policy", specs, [&](const Params& p) -> std::unique_ptr<Policy> {
           seen = TextParam(p, specs, "model") + "|" + std::to_string(Param(p, specs, "alpha"));
           return nullptr;
         }});
  r.Make("texty", {});
  EXPECT_EQ(seen, "agent/sbert/models/finetuned|0.500000");
  r.Make("texty", {{"model", "elsewhere"}, {"alpha", 2}});
  EXPECT_EQ(seen, "elsewhere|2.000000");
  try {
    r.Make("texty", {{"model", 3}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'model': expected a text"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ParamValue::Parse("0.25"), ParamValue(0.25));
  EXPECT_EQ(ParamValue::Parse("sbert-base"), ParamValue("sbert-base"));
  EXPECT_EQ(ParamValue::Parse("1e3x"), ParamValue("1e3x"));
  EXPECT_EQ(ParamValue(2).ToString(), "2.000000");
}

}  // namespace
}  // namespace zsn::agent
