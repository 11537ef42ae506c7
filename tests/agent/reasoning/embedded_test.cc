#include "agent/reasoning/embedded.h"

#include <set>

#include <gtest/gtest.h>

#include "agent/reasoning/registry.h"
#include "core/error.h"

namespace zsn::agent::reasoning {
namespace {

using api::ObjectCategory;
using api::RoomType;

std::vector<double> Room(RoomType t) {
  std::vector<double> v(api::kNumRoomTypes, 0.0);
  v[static_cast<int>(t)] = 1.0;
  return v;
}

Candidate Frontier(int id, double path, std::vector<double> rooms) {
  Candidate c;
  c.id = id;
  c.path_length = path;
  c.rooms = std::move(rooms);
  return c;
}

TEST(EmbeddedReasoner, ABathroomFrontierWinsForAToiletEvenFarther) {
  auto r = EmbeddedReasoner::Make({});
  Request q;
  q.question = Question::kFrontiers;
  q.target = ObjectCategory::kToilet;
  q.candidates = {Frontier(1, 2.0, Room(RoomType::kKitchen)), Frontier(2, 9.0, Room(RoomType::kBathroom)),
                  Frontier(3, 4.0, {})};
  const Reply a = r->Ask(q);
  ASSERT_EQ(a.ranked.size(), 3u);
  EXPECT_EQ(a.ranked[0].id, 2);
  EXPECT_FALSE(a.failed);
  EXPECT_NE(a.reason.find("frontier 2"), std::string::npos) << a.reason;
  // value * exp(-path / 15): P(toilet | bathroom) e^(-9/15) against the others'.
  const CommonsenseTables& t = r->tables();
  EXPECT_NEAR(a.ranked[0].score, t.ObjectInRoom(RoomType::kBathroom, ObjectCategory::kToilet) * std::exp(-9.0 / 15.0), 1e-9);
}

TEST(EmbeddedReasoner, EqualRoomsGoToTheNearerFrontier) {
  auto r = EmbeddedReasoner::Make({});
  Request q;
  q.question = Question::kFrontiers;
  q.target = ObjectCategory::kBed;
  q.candidates = {Frontier(1, 8.0, Room(RoomType::kBedroom)), Frontier(2, 3.0, Room(RoomType::kBedroom))};
  EXPECT_EQ(r->Ask(q).ranked[0].id, 2);
}

// A frontier with the region behind it (m^2 of each room type, m^2 unknown).
Candidate Opening(int id, double path, RoomType room, double area, double unknown = 0.0) {
  Candidate c;
  c.id = id;
  c.path_length = path;
  c.beyond.assign(api::kNumRoomTypes, 0.0);
  c.beyond[static_cast<int>(room)] = area;
  c.beyond_unknown = unknown;
  return c;
}

// By what lies behind: for a toilet a small bathroom 12 m away beats a large
// living room 3 m away and a large unknown 3 m away; for a sofa the living
// room wins. The room around a frontier (Candidate::rooms) does not count
// once the region behind is given.
TEST(EmbeddedReasoner, AFrontierIsWorthWhatLiesBehindIt) {
  auto r = EmbeddedReasoner::Make({});
  Request q;
  q.question = Question::kFrontiers;
  q.target = ObjectCategory::kToilet;
  q.candidates = {Opening(1, 3.0, RoomType::kLivingRoom, 30.0), Opening(2, 12.0, RoomType::kBathroom, 6.0),
                  Opening(3, 3.0, RoomType::kLivingRoom, 0.0, 30.0)};
  for (Candidate& c : q.candidates) c.rooms = Room(RoomType::kBathroom);  // the seen side: ignored
  Reply a = r->Ask(q);
  ASSERT_EQ(a.ranked.size(), 3u);
  EXPECT_EQ(a.ranked[0].id, 2) << a.reason;
  EXPECT_NE(a.reason.find("beyond it"), std::string::npos) << a.reason;
  q.target = ObjectCategory::kSofa;
  a = r->Ask(q);
  EXPECT_EQ(a.ranked[0].id, 1) << a.reason;
  // Scores are chances times the index's factor: in [0, 1].
  for (const Ranked& x : a.ranked) {
    EXPECT_GE(x.score, 0.0);
    EXPECT_LE(x.score, 1.0);
  }
}

// One value by hand: 4 m^2 of bathroom behind a frontier at the robot make
// n = 1 - e^-1 = 0.632 bathrooms, so p = 1 - (1 - P(toilet | bathroom))^0.632;
// with the shipped tables' 0.7429, 1 - 0.2571^0.632 = 0.576, and the index
// is 1 at no path or turn.
TEST(EmbeddedReasoner, TheChanceOfARegionByHand) {
  auto r = EmbeddedReasoner::Make({});
  Request q;
  q.question = Question::kFrontiers;
  q.target = ObjectCategory::kToilet;
  q.candidates = {Opening(1, 0.0, RoomType::kBathroom, 4.0)};
  ASSERT_NEAR(r->tables().ObjectInRoom(RoomType::kBathroom, ObjectCategory::kToilet), 0.7429, 1e-4);
  EXPECT_NEAR(r->Ask(q).ranked[0].score, 0.576, 1e-3);
  EXPECT_NEAR(r->Ask(q).ranked[0].chance, 0.576, 1e-3) << "at no cost the score is the chance";
  // 20 m of path and 0 m of turns halve the score (search_cost 20 m), not the chance.
  q.candidates[0].path_length = 20.0;
  EXPECT_NEAR(r->Ask(q).ranked[0].score, 0.288, 1e-3);
  EXPECT_NEAR(r->Ask(q).ranked[0].chance, 0.576, 1e-3);
  // Without a region (the old rule, of the seen side) the reply gives no chance.
  q.candidates[0].beyond.clear();
  EXPECT_LT(r->Ask(q).ranked[0].chance, 0.0);
  q.candidates[0] = Opening(1, 0.0, RoomType::kBathroom, 4.0);
  // A negative or non-finite area is an error.
  q.candidates[0].beyond_unknown = -1.0;
  EXPECT_THROW(r->Ask(q), Error);
  q.candidates[0].beyond_unknown = std::nan("");
  EXPECT_THROW(r->Ask(q), Error);
}

TEST(EmbeddedReasoner, BehindAlikeTheNearerAndLessTurnedWins) {
  auto r = EmbeddedReasoner::Make({});
  Request q;
  q.question = Question::kFrontiers;
  q.target = ObjectCategory::kBed;
  q.candidates = {Opening(1, 8.0, RoomType::kBedroom, 10.0), Opening(2, 3.0, RoomType::kBedroom, 10.0)};
  EXPECT_EQ(r->Ask(q).ranked[0].id, 2);
  // The same path, but the second needs a half turn (6 turns of 1 m each).
  q.candidates[0].path_length = 3.0;
  q.candidates[1].turn_cost = 6.0;
  EXPECT_EQ(r->Ask(q).ranked[0].id, 1);
  // A closed corner (nothing behind it) is worth nothing; more unknown is worth more.
  q.candidates = {Opening(1, 1.0, RoomType::kBedroom, 0.0), Opening(2, 5.0, RoomType::kBedroom, 0.0, 10.0),
                  Opening(3, 5.0, RoomType::kBedroom, 0.0, 40.0)};
  const Reply a = r->Ask(q);
  EXPECT_EQ(a.ranked[0].id, 3);
  EXPECT_EQ(a.ranked[2].id, 1);
  EXPECT_EQ(a.ranked[2].score, 0.0);
  // A region of the wrong size is an error, not a silent fallback.
  q.candidates[0].beyond.resize(3);
  EXPECT_THROW(r->Ask(q), Error);
}

TEST(EmbeddedReasoner, CommonsenseObjectsAndClassification) {
  auto r = EmbeddedReasoner::Make({});
  Request rooms;
  rooms.question = Question::kRooms;
  rooms.target = ObjectCategory::kBed;
  for (RoomType t : api::AllRoomTypes()) {
    Candidate c;
    c.id = static_cast<int>(t);
    c.room = t;
    rooms.candidates.push_back(c);
  }
  const Reply a = r->Ask(rooms);
  EXPECT_EQ(a.ranked[0].id, static_cast<int>(RoomType::kBedroom));
  EXPECT_GT(a.ranked[0].score, 0.5);  // a probability, not normalised to the best
  Request objects;
  objects.question = Question::kObjects;
  objects.target = ObjectCategory::kToilet;
  Candidate sofa, sink;
  sofa.id = 1, sofa.objects = {ObjectCategory::kSofa}, sofa.path_length = 1.0;
  sink.id = 2, sink.objects = {ObjectCategory::kSink}, sink.path_length = 3.0;
  objects.candidates = {sofa, sink};
  const Reply near = r->Ask(objects);
  EXPECT_EQ(near.ranked[0].id, 2);
  // Its chance is P(target | beside a sink), whatever the path; the score falls with the path.
  const double p_sink = r->tables().Cooccurrence(ObjectCategory::kSink, ObjectCategory::kToilet);
  EXPECT_DOUBLE_EQ(near.ranked[0].chance, p_sink);
  objects.candidates[1].path_length = 1.0;
  const Reply nearer = r->Ask(objects);
  EXPECT_DOUBLE_EQ(nearer.ranked[0].chance, p_sink);
  EXPECT_LT(near.ranked[0].score, nearer.ranked[0].score);
  Request classify = rooms;
  classify.question = Question::kClassify;
  classify.objects = {ObjectCategory::kStove, ObjectCategory::kRefrigerator};
  EXPECT_EQ(r->Ask(classify).ranked[0].id, static_cast<int>(RoomType::kKitchen));
}

// The fallback answers a failed call with the primary's kind of answer: a
// rank-only primary (openai) gets no chances from the embedded fallback.
TEST(FallbackReasoner, AFallbackReplyCarriesNoChances) {
  auto failing = std::make_unique<ScriptedReasoner>([](const Request&) {
    Reply r;
    r.failed = true;
    r.status = "timeout";
    return r;
  });
  auto backup = std::make_unique<ScriptedReasoner>([](const Request&) {
    Reply r;
    r.ranked = {{2, 0.4, 0.5}, {1, 0.1, 0.2}};
    return r;
  });
  FallbackReasoner f(std::move(failing), std::move(backup));
  EXPECT_FALSE(f.gives_chances());
  const Reply a = f.Ask(Request{});
  EXPECT_TRUE(a.fallback);
  EXPECT_EQ(a.status, "timeout");
  ASSERT_EQ(a.ranked.size(), 2u);
  EXPECT_EQ(a.ranked[0].id, 2);
  for (const Ranked& x : a.ranked) EXPECT_LT(x.chance, 0.0);
}

// A primary that gives chances (the embedded reasoner behind a replay-only
// cache) keeps the fallback's: its misses answer like its hits.
TEST(FallbackReasoner, APrimaryWithChancesKeepsTheFallbacksChances) {
  class Missing final : public Reasoner {
   public:
    Reply Ask(const Request&) override {
      Reply r;
      r.failed = true;
      r.status = "cache miss";
      return r;
    }
    std::string name() const override { return "missing"; }
    bool gives_chances() const override { return true; }
  };
  FallbackReasoner f(std::make_unique<Missing>(), EmbeddedReasoner::Make({}));
  EXPECT_TRUE(f.gives_chances());
  Request q;
  q.question = Question::kFrontiers;
  q.target = ObjectCategory::kToilet;
  q.candidates = {Opening(1, 3.0, RoomType::kBathroom, 6.0)};
  const Reply a = f.Ask(q);
  EXPECT_TRUE(a.fallback);
  ASSERT_EQ(a.ranked.size(), 1u);
  EXPECT_GT(a.ranked[0].chance, 0.0);
  EXPECT_TRUE(EmbeddedReasoner::Make({})->gives_chances());
}

TEST(RandomReasoner, APermutationFromTheSeed) {
  Request q;
  q.question = Question::kFrontiers;
  for (int i = 1; i <= 6; ++i) q.candidates.push_back(Frontier(i, 1.0, {}));
  RandomReasoner r;
  r.Reset(5);
  const Reply a = r.Ask(q);
  std::set<int> ids;
  for (const Ranked& x : a.ranked) ids.insert(x.id);
  EXPECT_EQ(ids.size(), 6u);
  r.Reset(5);
  const Reply b = r.Ask(q);
  for (size_t i = 0; i < a.ranked.size(); ++i) EXPECT_EQ(a.ranked[i].id, b.ranked[i].id);
  r.Reset(6);
  const Reply c = r.Ask(q);
  bool differs = false;
  for (size_t i = 0; i < a.ranked.size(); ++i) differs |= a.ranked[i].id != c.ranked[i].id;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace zsn::agent::reasoning
