#include "agent/reasoning/embedded.h"

#include <set>

#include <gtest/gtest.h>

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
  sink.id = 2, sink.objects = {ObjectCategory::kSink}, sink.path_length = 1.0;
  objects.candidates = {sofa, sink};
  EXPECT_EQ(r->Ask(objects).ranked[0].id, 2);
  Request classify = rooms;
  classify.question = Question::kClassify;
  classify.objects = {ObjectCategory::kStove, ObjectCategory::kRefrigerator};
  EXPECT_EQ(r->Ask(classify).ranked[0].id, static_cast<int>(RoomType::kKitchen));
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
