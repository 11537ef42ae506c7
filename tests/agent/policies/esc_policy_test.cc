#include "agent/policies/esc_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "agent/policies/policy.h"
#include "agent/reasoning/commonsense.h"
#include "agent/reasoning/registry.h"
#include "core/error.h"

namespace zsn::agent {
namespace {

// A free 10 x 10 m map with frontiers at the given points (path = straight line).
struct World {
  MapFrame frame;
  std::vector<Frontier> frontiers;
  ObjectMap objects;
  Rng rng{0};
  explicit World(const std::vector<Eigen::Vector2d>& at) {
    frame.grid = cv::Mat(100, 100, CV_8U, cv::Scalar(static_cast<int>(Cell::kFree)));
    for (const Eigen::Vector2d& p : at) {
      Frontier f;
      f.centroid = p;
      f.waypoint = p;
      f.path_length = p.norm();
      frontiers.push_back(f);
    }
  }
  void See(api::ObjectCategory k, const Eigen::Vector2d& p) {
    Detection d;
    d.category = k;
    d.score = 1.0f;
    d.position = Eigen::Vector3d(p.x(), p.y(), 0.5);
    objects.Add({d, d}, 0);  // two detections: confidence 2
  }
  GoalContext Context(api::ObjectCategory target) {
    GoalContext c;
    c.target = target;
    c.map = &frame;
    c.frontiers = &frontiers;
    c.objects = &objects;
    c.rng = &rng;
    return c;
  }
};

TEST(EscSelector, WithNothingSeenTheNearestFrontier) {
  auto s = MakeEscSelector({});
  World w({{6, 0}, {3, 0}, {0, 8}});
  EXPECT_EQ(s->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(1));
}

// Two frontiers 4 m and 5 m away; a sink (a bathroom object that goes with a
// toilet) beside the farther one, a stove beside the nearer one: the object
// and room rules outweigh 1 m of distance.
TEST(EscSelector, ObjectsThatGoWithTheTargetDrawItToTheirFrontier) {
  const auto& tables = *reasoning::CommonsenseTables::Shared(reasoning::kCommonsensePath);
  ASSERT_GT(tables.Cooccurrence(api::ObjectCategory::kSink, api::ObjectCategory::kToilet),
            tables.Cooccurrence(api::ObjectCategory::kStove, api::ObjectCategory::kToilet));
  World w({{4, 0}, {0, 5}});
  w.See(api::ObjectCategory::kStove, {4.5, 0.5});
  w.See(api::ObjectCategory::kSink, {0.5, 5.5});
  auto s = MakeEscSelector({});
  EXPECT_EQ(s->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(1));
  // With the commonsense weighed at nothing, distance decides again.
  EscConfig distance_only;
  distance_only.w_object = 0.0;
  distance_only.w_room = 0.0;
  EXPECT_EQ(MakeEscSelector(distance_only)->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(0));
  // Objects farther than near_distance from a frontier do not count for it.
  EscConfig short_reach;
  short_reach.near_distance = 0.3;
  EXPECT_EQ(MakeEscSelector(short_reach)->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(0));
}

TEST(EscSelector, RegisteredWithItsWeights) {
  const PolicyEntry* e = PolicyRegistry::Default().Find("esc");
  ASSERT_NE(e, nullptr);
  std::vector<std::string> names;
  for (const ParamSpec& p : e->params) names.push_back(p.name);
  for (const char* want : {"w_object", "w_room", "w_distance", "near_distance", "switch_margin", "commonsense_tables", "reasoner"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  }
  EXPECT_NE(PolicyRegistry::Default().Make("esc", {{"w_room", 2.0}}), nullptr);
  EXPECT_THROW(PolicyRegistry::Default().Make("esc", {{"near_distance", 0.0}}), Error);
  for (const char* backend : {"tables", "embedded", "random"}) {
    EXPECT_NE(PolicyRegistry::Default().Make("esc", {{"reasoner", std::string(backend)}}), nullptr) << backend;
  }
  try {
    PolicyRegistry::Default().Make("esc", {{"reasoner", std::string("oracle")}});
    ADD_FAILURE() << "an unknown reasoner was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tables, embedded, openai, random"), std::string::npos) << e.what();
  }
}

// A reasoner that says: toilets are in bathrooms; a sink makes a bathroom and
// goes with a toilet, a stove makes a kitchen and does not (or the reverse,
// `swapped`). Counts the questions by kind.
struct Scripted {
  bool swapped = false;
  bool fail = false;
  std::map<reasoning::Question, int> asked;
  std::unique_ptr<reasoning::Reasoner> Make() {
    return std::make_unique<reasoning::ScriptedReasoner>([this](const reasoning::Request& r) {
      ++asked[r.question];
      reasoning::Reply reply;
      if (fail) {
        reply.failed = true;
        reply.status = "timeout";
        return reply;
      }
      const api::ObjectCategory good = swapped ? api::ObjectCategory::kStove : api::ObjectCategory::kSink;
      for (const reasoning::Candidate& c : r.candidates) {
        double s = 0.0;
        if (r.question == reasoning::Question::kRooms) s = c.room == api::RoomType::kBathroom ? 0.9 : 0.01;
        if (r.question == reasoning::Question::kClassify) {
          const bool has_good = std::find(r.objects.begin(), r.objects.end(), good) != r.objects.end();
          s = (c.room == api::RoomType::kBathroom) == has_good ? 0.8 : 0.02;
        }
        if (r.question == reasoning::Question::kObjects) s = c.objects.at(0) == good ? 0.9 : 0.0;
        reply.ranked.push_back({c.id, s});
      }
      return reply;
    });
  }
};

TEST(EscSelector, AReasonerGivesTheRulesTheirProbabilities) {
  World w({{4, 0}, {0, 5}});
  w.See(api::ObjectCategory::kStove, {4.5, 0.5});
  w.See(api::ObjectCategory::kSink, {0.5, 5.5});
  Scripted script;
  auto s = MakeEscSelector({}, script.Make());
  s->Reset(api::ObjectCategory::kToilet, 1);
  EXPECT_EQ(s->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(1));
  // One question of each kind: the rooms once, both objects in one question,
  // one classification per frontier's set of objects.
  EXPECT_EQ(script.asked[reasoning::Question::kRooms], 1);
  EXPECT_EQ(script.asked[reasoning::Question::kObjects], 1);
  EXPECT_EQ(script.asked[reasoning::Question::kClassify], 2);
  EXPECT_EQ(s->reasoning().calls, 4);
  EXPECT_TRUE(s->reasoning().active);
  // Asked again on the same map: every answer is remembered for the episode.
  EXPECT_EQ(s->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(1));
  EXPECT_EQ(s->reasoning().calls, 4);

  // The reasoner's commonsense, not the tables', decides: reversed, the stove's frontier.
  Scripted reversed;
  reversed.swapped = true;
  auto r = MakeEscSelector({}, reversed.Make());
  r->Reset(api::ObjectCategory::kToilet, 1);
  EXPECT_EQ(r->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(0));

  // A new episode asks again.
  s->Reset(api::ObjectCategory::kToilet, 2);
  EXPECT_EQ(s->reasoning().calls, 0);
  s->Choose(w.Context(api::ObjectCategory::kToilet));
  EXPECT_EQ(script.asked[reasoning::Question::kRooms], 2);
}

TEST(EscSelector, FailedRepliesLeaveTheDistanceToDecide) {
  World w({{4, 0}, {0, 5}});
  w.See(api::ObjectCategory::kSink, {0.5, 5.5});
  Scripted script;
  script.fail = true;
  auto s = MakeEscSelector({}, script.Make());
  s->Reset(api::ObjectCategory::kToilet, 1);
  EXPECT_EQ(s->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(0));
  EXPECT_EQ(s->reasoning().failures, s->reasoning().calls);
  EXPECT_GT(s->reasoning().calls, 0);
}

// Ids that are no candidate (a room type or category out of range) and scores
// that are not numbers are left out, not indexed.
TEST(EscSelector, RepliesOutsideTheCandidatesAreLeftOut) {
  World w({{4, 0}, {0, 5}});
  w.See(api::ObjectCategory::kSink, {0.5, 5.5});
  auto s = MakeEscSelector({}, std::make_unique<reasoning::ScriptedReasoner>([](const reasoning::Request&) {
                              reasoning::Reply r;
                              r.ranked = {{100000, 1.0}, {-7, 1.0}, {0, std::nan("")}};
                              return r;
                            }));
  s->Reset(api::ObjectCategory::kToilet, 1);
  EXPECT_EQ(s->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(0));
}

// The embedded reasoner answers from the same tables: it also sends the
// toilet search to the sink's frontier.
TEST(EscSelector, TheEmbeddedReasonerAgreesWithTheTablesHere) {
  World w({{4, 0}, {0, 5}});
  w.See(api::ObjectCategory::kStove, {4.5, 0.5});
  w.See(api::ObjectCategory::kSink, {0.5, 5.5});
  auto s = MakeEscSelector({}, reasoning::MakeReasoner({}));
  s->Reset(api::ObjectCategory::kToilet, 1);
  EXPECT_EQ(s->Choose(w.Context(api::ObjectCategory::kToilet)), std::optional<size_t>(1));
}

}  // namespace
}  // namespace zsn::agent
