// Adding a part of each kind from a test's own file: a reasoner backend, a
// room classifier, a goal strategy and a policy, each with a declared flag,
// registered by name and then used through the same paths a suite uses
// (PolicyRegistry::Default().Make with the flags a suite would set). This
// executable holds only this file, and every test adds the fakes before the
// policy registry is first used, so the policies list the fakes' flags.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>

#include "agent/eam/eam.h"
#include "agent/eam/room_classifiers.h"
#include "agent/policies/strategies.h"
#include "agent/reasoning/registry.h"
#include "scenes/furnish/furnisher.h"
#include "core/error.h"
#include "sim/env/env.h"
#include "tests/scenes/fixtures.h"

namespace zsn::agent {
namespace {

constexpr api::RoomType kFakeRoom = api::RoomType::kKitchen;

std::atomic<int> reasoner_calls{0}, classifier_calls{0}, strategy_calls{0}, strategy_saw_eam{0};
std::atomic<double> reasoner_bias{-1.0};

// Ranks the candidates last first; made with its flag's value.
class ReversingReasoner final : public reasoning::Reasoner {
 public:
  reasoning::Reply Ask(const reasoning::Request& request) override {
    ++reasoner_calls;
    reasoning::Reply r;
    std::vector<int> ids = reasoning::CandidateIds(request);
    std::reverse(ids.begin(), ids.end());
    for (size_t i = 0; i < ids.size(); ++i) r.ranked.push_back({ids[i], 1.0 / (1.0 + i)});
    r.reason = "the last first";
    return r;
  }
  std::string name() const override { return "fake-reasoner"; }
};

// Every frame is the room its flag names.
class OneRoomClassifier final : public eam::RoomClassifier {
 public:
  explicit OneRoomClassifier(int room) : room_(room) {}
  std::vector<double> Classify(const eam::FrameEvidence&) const override {
    ++classifier_calls;
    std::vector<double> p(api::kNumRoomTypes, 0.0);
    p[room_] = 1.0;
    return p;
  }
  std::string name() const override { return "fake-classifier"; }

 private:
  int room_;
};

// The costliest frontier (its flag 1) or the cheapest.
class EndFrontier final : public GoalSelector {
 public:
  explicit EndFrontier(bool last) : last_(last) {}
  std::optional<size_t> Choose(const GoalContext& c) override {
    ++strategy_calls;
    strategy_saw_eam += c.eam != nullptr;
    if (c.frontiers->empty()) return std::nullopt;
    return last_ ? c.frontiers->size() - 1 : 0;
  }

 private:
  bool last_;
};

// Turns left `turns` times, then stops.
class TurningPolicy final : public Policy {
 public:
  explicit TurningPolicy(int turns) : turns_(turns) {}
  void Reset(const Task&, const api::Observation&) override { left_ = turns_; }
  api::Action Act(const api::Observation&) override {
    return left_-- > 0 ? api::Action::kTurnLeft : api::Action::kStop;
  }
  std::string stop_reason() const override { return "turned enough"; }

 private:
  int turns_, left_ = 0;
};

struct Turns {
  int turns = 3;
};
struct Pick {
  bool last = true;
};

void AddFakes() {
  static std::once_flag once;
  std::call_once(once, [] {
    reasoning::Backends().Add({"fake-reasoner", "ranks the candidates last first",
                               {{"fake_reasoner_bias", 0.0, "a flag of the fake backend"}},
                               [](const api::Params& p) -> std::unique_ptr<reasoning::Reasoner> {
                                 reasoner_bias = p.at("fake_reasoner_bias").number();
                                 return std::make_unique<ReversingReasoner>();
                               },
                               false});
    eam::RoomClassifiers().Add({"fake-classifier", "every frame is one room",
                                {{"fake_room", static_cast<int>(api::RoomType::kBathroom), "the room it answers"}},
                                [](const api::Params& p) -> std::shared_ptr<const eam::RoomClassifier> {
                                  return std::make_shared<OneRoomClassifier>(static_cast<int>(p.at("fake_room").number()));
                                }});
    static const ParamTable<Pick> pick = [] {
      ParamTable<Pick> t;
      t.Add("fake_pick_last", &Pick::last, "1: the costliest frontier; 0: the cheapest");
      return t;
    }();
    AddStrategy({"fake-strategy", "the costliest frontier, keeping an EAM", true, pick.Specs(), {},
                 [](const Params& p) { return std::make_unique<EndFrontier>(pick.Bind(p).last); }});
    static const ParamTable<Turns> turns = [] {
      ParamTable<Turns> t;
      t.Add("fake_turns", &Turns::turns, "turns before it stops");
      return t;
    }();
    PolicyRegistry::Default().Add({"fake-policy", "turns, then stops", turns.Specs(), [](const Params& p) {
                                     return std::make_unique<TurningPolicy>(turns.Bind(p).turns);
                                   }});
  });
}

bool Declares(const std::string& policy, const std::string& flag) {
  const PolicyEntry* e = PolicyRegistry::Default().Find(policy);
  if (!e) return false;
  return std::any_of(e->params.begin(), e->params.end(), [&](const ParamSpec& s) { return s.name == flag; });
}

// One episode of `policy` in the two-room fixture, looking for a toilet it
// does not hold (so it explores), at most 150 steps.
struct EpisodeRun {
  int steps = 0;
  bool called_stop = false;
  std::unique_ptr<Policy> policy;
};
EpisodeRun Episode(const std::string& policy, const Params& params) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  const auto scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  sim::Env env(scene, {});
  sim::Episode e;
  e.id = "t";
  e.start = {6.5, 2.0, 0.0};
  e.target = api::ObjectCategory::kToilet;
  api::Observation o = env.Reset(e);
  EpisodeRun r;
  r.policy = PolicyRegistry::Default().Make(policy, params);
  Task task;
  task.target = e.target;
  task.seed = 1;
  r.policy->Reset(task, o);
  while (!env.done() && env.steps() < 150) o = env.Step(r.policy->Act(o));
  r.steps = env.steps();
  r.called_stop = env.called_stop();
  return r;
}

TEST(Parts, EachFakeIsListedWithItsFlagsWhereItBelongs) {
  AddFakes();
  // The backend's flag in every policy that asks a reasoner, the classifier's
  // in every policy that keeps an EAM, and nowhere else.
  EXPECT_TRUE(Declares("eam-mhr", "fake_reasoner_bias"));
  EXPECT_TRUE(Declares("esc", "fake_reasoner_bias"));
  EXPECT_FALSE(Declares("eam-frontier", "fake_reasoner_bias"));
  EXPECT_TRUE(Declares("eam-mhr", "fake_room"));
  EXPECT_TRUE(Declares("eam-frontier", "fake_room"));
  EXPECT_FALSE(Declares("frontier", "fake_room"));
  // The strategy is a policy with the loop's flags, the EAM's and its own.
  EXPECT_TRUE(Declares("fake-strategy", "fake_pick_last"));
  EXPECT_TRUE(Declares("fake-strategy", "stop_distance"));
  EXPECT_TRUE(Declares("fake-strategy", "fake_room"));
  EXPECT_TRUE(Declares("fake-policy", "fake_turns"));
  EXPECT_FALSE(Declares("fake-policy", "stop_distance"));
  const std::vector<std::string> kinds = Strategies().names();
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "fake-strategy"), kinds.end());
  // Names are taken once; a flag of the wrong kind is an error naming it.
  EXPECT_THROW(reasoning::Backends().Add({"embedded", "again", {}, nullptr, false}), Error);
  try {
    PolicyRegistry::Default().Make("fake-strategy", {{"fake_pick_last", "yes"}});
    ADD_FAILURE() << "a text taken for a number";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fake_pick_last"), std::string::npos) << e.what();
  }
}

// The paper's agent with the fake backend and the fake classifier, chosen by
// name with their flags: the backend answers its questions, and the room
// layer holds the classifier's one room only.
TEST(Parts, TheFakeBackendAndClassifierDriveEamMhr) {
  AddFakes();
  reasoner_calls = classifier_calls = 0;
  const int room = static_cast<int>(kFakeRoom);
  const EpisodeRun r = Episode("eam-mhr", {{"reasoner", "fake-reasoner"},
                                    {"fake_reasoner_bias", 2.5},
                                    {"room_classifier", "fake-classifier"},
                                    {"fake_room", room},
                                    {"diffusion", 0}});
  EXPECT_EQ(reasoner_bias.load(), 2.5);
  EXPECT_GT(reasoner_calls.load(), 0) << r.steps << " steps, " << r.policy->stop_reason();
  EXPECT_EQ(r.policy->stats().reasoning.calls, reasoner_calls.load());
  EXPECT_GT(classifier_calls.load(), 0);
  RoomTypeMap m;
  ASSERT_TRUE(r.policy->room_map(&m));
  int typed = 0, other = 0;
  for (int8_t t : m.type) {
    typed += t >= 0;
    other += t >= 0 && t != room;
  }
  EXPECT_GT(typed, 0);
  EXPECT_EQ(other, 0) << "every typed cell is the fake's room";
}

TEST(Parts, TheFakeStrategyAndPolicyRunByName) {
  AddFakes();
  strategy_calls = strategy_saw_eam = 0;
  const EpisodeRun s = Episode("fake-strategy", {{"diffusion", 0}, {"room_classifier", "fake-classifier"}});
  EXPECT_GT(strategy_calls.load(), 0);
  EXPECT_EQ(strategy_saw_eam.load(), strategy_calls.load()) << "a strategy that keeps an EAM is handed it";
  RoomTypeMap m;
  EXPECT_TRUE(s.policy->room_map(&m));
  const EpisodeRun p = Episode("fake-policy", {{"fake_turns", 4}});
  EXPECT_EQ(p.steps, 5);
  EXPECT_TRUE(p.called_stop);
  EXPECT_EQ(p.policy->stop_reason(), "turned enough");
}

}  // namespace
}  // namespace zsn::agent
