#include "agent/policies/mhr_policy.h"

#include <atomic>
#include <map>
#include <filesystem>
#include <regex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "agent/eam/eam.h"
#include "agent/reasoning/embedded.h"
#include "agent/reasoning/registry.h"
#include "benchmark/metrics/metrics.h"
#include "sim/env/env.h"
#include "scenes/furnish/furnisher.h"
#include "scenes/procgen/house_generator.h"
#include "tests/agent/eam/strip_fixture.h"
#include "tests/agent/reasoning/chat_endpoint.h"
#include "tests/scenes/fixtures.h"

namespace zsn::agent {
namespace {

namespace rs = reasoning;

// A free 10 x 10 m map, and frontiers of a few cells around the given points.
struct World {
  MapFrame frame;
  std::vector<Frontier> frontiers;
  ObjectMap objects;
  Rng rng{0};
  World(const std::vector<Eigen::Vector2d>& at) {
    frame.grid = cv::Mat(100, 100, CV_8U, cv::Scalar(static_cast<int>(Cell::kFree)));
    for (const Eigen::Vector2d& p : at) {
      Frontier f;
      const cv::Point c = frame.ToCell(p.x(), p.y());
      for (int d = -2; d <= 2; ++d) f.cells.push_back({c.x + d, c.y});
      f.centroid = p;
      f.waypoint = p;
      f.waypoint_cell = c;
      f.path_length = p.norm();
      frontiers.push_back(f);
    }
  }
  GoalContext Context(int step) {
    GoalContext c;
    c.target = api::ObjectCategory::kToilet;
    c.pose = {0.05, 0.05, 0.0};
    c.step = step;
    c.map = &frame;
    c.frontiers = &frontiers;
    c.objects = &objects;
    c.rng = &rng;
    c.path_lengths = [](const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& to) {
      std::vector<double> d;
      for (const Eigen::Vector2d& p : to) d.push_back((p - from).norm());
      return d;
    };
    return c;
  }
};

TEST(MhrSelector, AsksCommonsenseOnceAndFollowsTheEnvironmentLevelsChoice) {
  std::vector<rs::Question> asked;
  auto reasoner = std::make_unique<rs::ScriptedReasoner>([&asked](const rs::Request& q) {
    asked.push_back(q.question);
    rs::Reply r;
    if (q.question == rs::Question::kRooms) {
      r.ranked = {{static_cast<int>(api::RoomType::kBathroom), 0.9}};
    } else {
      // The farthest frontier first, far ahead of the others.
      r.ranked = {{3, 0.9}, {1, 0.1}, {2, 0.1}};
    }
    return r;
  });
  MhrConfig c;
  c.reason_every = 10;
  auto s = MakeMhrSelector(c, std::move(reasoner));
  s->Reset(api::ObjectCategory::kToilet, 1);
  World w({{2, 0}, {4, 0}, {8, 0}});
  GoalContext ctx = w.Context(0);
  EXPECT_FALSE(s->SearchPoint(ctx));
  EXPECT_EQ(s->Choose(ctx), std::optional<size_t>(2));
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[0], rs::Question::kRooms);
  EXPECT_EQ(asked[1], rs::Question::kFrontiers);
  // No event before reason_every steps: no new question.
  ctx = w.Context(5);
  EXPECT_FALSE(s->SearchPoint(ctx));
  EXPECT_EQ(s->Choose(ctx), std::optional<size_t>(2));
  EXPECT_EQ(asked.size(), 2u);
  // The goal vanishes: the environment level is asked again, not commonsense.
  w.frontiers.pop_back();
  ctx = w.Context(6);
  s->SearchPoint(ctx);
  EXPECT_EQ(asked.size(), 3u);
  EXPECT_EQ(asked[2], rs::Question::kFrontiers);
  const ReasoningStats st = s->reasoning();
  EXPECT_TRUE(st.active);
  EXPECT_EQ(st.calls, 3);
}

TEST(MhrSelector, TheKeptFrontiersAreVisitedInTourOrder) {
  // Both kept frontiers score alike and no chance is given; the tour from the
  // robot at the origin goes to the one at 3 m before the one at 6 m,
  // whatever the ranking says.
  auto reasoner = std::make_unique<rs::ScriptedReasoner>([](const rs::Request& q) {
    rs::Reply r;
    if (q.question == rs::Question::kRooms) {
      r.ranked = {{static_cast<int>(api::RoomType::kBathroom), 0.9}};
    } else {
      r.ranked = {{1, 0.8}, {2, 0.7}};
    }
    return r;
  });
  MhrConfig c;
  c.frontier_picks = 2;
  auto s = MakeMhrSelector(c, std::move(reasoner));
  s->Reset(api::ObjectCategory::kToilet, 1);
  // The 3 m frontier second, so that the answer is not Choose's fallback (0).
  World w({{6, 0}, {3, 0}});
  GoalContext ctx = w.Context(0);
  s->SearchPoint(ctx);
  EXPECT_EQ(s->Choose(ctx), std::optional<size_t>(1));
}

// Without the TSP (the ablation) the kept points go nearest by path first.
// From the origin to A (1, 1), B (1.5, 0), C (2, 2): nearest first goes to A
// (1.41 m) and on (4.59 m in all); the tour goes B, A, C (4.03 m). (The
// reply gives no chances: the search tour is the shortest tour; tsp_test and
// TheTourWeighsTheReasonersChancesNotItsScores have the cases where they
// differ.)
TEST(MhrSelector, WithoutTheTspTheNearestKeptFrontierComesFirst) {
  auto script = [](const rs::Request& q) {
    rs::Reply r;
    if (q.question == rs::Question::kRooms) {
      r.ranked = {{static_cast<int>(api::RoomType::kBathroom), 0.9}};
    } else {
      // Scores only, no chances: the search tour is the shortest tour.
      r.ranked = {{1, 0.010}, {2, 0.0095}, {3, 0.009}};
    }
    return r;
  };
  // C, B, A: neither answer is Choose's fallback (index 0).
  World w({{2.0, 2.0}, {1.5, 0.05}, {1.0, 1.0}});
  for (bool tsp : {true, false}) {
    SCOPED_TRACE(tsp);
    MhrConfig c;
    c.frontier_picks = 3;
    c.tsp = tsp;
    auto s = MakeMhrSelector(c, std::make_unique<rs::ScriptedReasoner>(script));
    s->Reset(api::ObjectCategory::kToilet, 1);
    GoalContext ctx = w.Context(0);
    s->SearchPoint(ctx);
    EXPECT_EQ(s->Choose(ctx), std::optional<size_t>(tsp ? 1 : 2));
  }
}

// The tour weighs the chances the reasoner gives, never its scores: A at
// 2 m is unlikely (0.05), B at 4 m likely (0.9), 4.47 m apart. Searched A
// then B the expected path is 2 + 0.95 x 4.47 = 6.25 m, B then A 4 + 0.1 x
// 4.47 = 4.45 m: B first. With the same ranking and no chances (a rank-only
// backend) the tour is the shortest one: A first (6.47 m against 8.47 m).
TEST(MhrSelector, TheTourWeighsTheReasonersChancesNotItsScores) {
  World w({{2.05, 0.05}, {0.05, 4.05}});
  for (bool chances : {true, false}) {
    SCOPED_TRACE(chances);
    auto script = [chances](const rs::Request& q) {
      rs::Reply r;
      if (q.question == rs::Question::kRooms) {
        r.ranked = {{static_cast<int>(api::RoomType::kBathroom), 0.9}};
      } else if (chances) {
        r.ranked = {{2, 0.5, 0.9}, {1, 0.45, 0.05}};
      } else {
        r.ranked = {{2, 0.5}, {1, 0.45}};
      }
      return r;
    };
    MhrConfig c;
    c.frontier_picks = 2;
    c.keep_score = 0.5;
    auto s = MakeMhrSelector(c, std::make_unique<rs::ScriptedReasoner>(script));
    s->Reset(api::ObjectCategory::kToilet, 1);
    GoalContext ctx = w.Context(0);
    s->SearchPoint(ctx);
    EXPECT_EQ(s->Choose(ctx), std::optional<size_t>(chances ? 1 : 0));
    // The chosen goal's chance, for the harness's calibration (none: < 0).
    if (chances) {
      EXPECT_DOUBLE_EQ(s->last_chance(), 0.9);
    } else {
      EXPECT_LT(s->last_chance(), 0.0);
    }
  }
}

// The LLM ablation asks only the environment level, as text: no commonsense
// question, no room vectors, the objects seen near each frontier listed.
TEST(MhrSelector, TextOnlyAsksTheFrontiersAsTextAndNothingElse) {
  std::vector<rs::Request> asked;
  auto reasoner = std::make_unique<rs::ScriptedReasoner>([&asked](const rs::Request& q) {
    asked.push_back(q);
    rs::Reply r;
    r.ranked = {{2, 0.9}, {1, 0.1}};
    return r;
  });
  MhrConfig c;
  c.text_only = true;
  auto s = MakeMhrSelector(c, std::move(reasoner));
  s->Reset(api::ObjectCategory::kToilet, 1);
  World w({{2, 0}, {4, 0}});
  Detection sink;
  sink.category = api::ObjectCategory::kSink;
  sink.score = 1.0f;
  sink.position = Eigen::Vector3d(4.5, 0.5, 0.8);
  for (int k = 0; k < 3; ++k) w.objects.Add({sink}, k);
  GoalContext ctx = w.Context(0);
  EXPECT_FALSE(s->SearchPoint(ctx));
  EXPECT_EQ(s->Choose(ctx), std::optional<size_t>(1));
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(asked[0].question, rs::Question::kChooseText);
  ASSERT_EQ(asked[0].candidates.size(), 2u);
  for (const rs::Candidate& k : asked[0].candidates) EXPECT_TRUE(k.rooms.empty());
  EXPECT_TRUE(asked[0].candidates[0].objects.empty());
  EXPECT_EQ(asked[0].candidates[1].objects, std::vector<api::ObjectCategory>{api::ObjectCategory::kSink});
  EXPECT_TRUE(asked[0].pictures.empty());
}

// Predicts `left` on the model grid's left half and `right` on its right
// half (the window is centred on the known part, at x = 0), floor 0.9.
class SplitInpainter final : public diffusion::Inpainter {
 public:
  SplitInpainter(api::RoomType left, api::RoomType right) : left_(left), right_(right) {}
  std::string name() const override { return "split"; }
  diffusion::RoomPrediction Inpaint(const diffusion::PlanGrid& observed) const override {
    diffusion::RoomPrediction p = diffusion::StartPrediction(observed, {});
    p.floor.assign(observed.cells.size(), 0.9f);
    for (int r = 0; r < observed.size; ++r) {
      for (int c = 0; c < observed.size; ++c) {
        const int i = r * observed.size + c;
        if (observed.cells[static_cast<size_t>(i)] != diffusion::kUnknown) continue;
        float* q = p.at(i);
        std::fill(q, q + diffusion::kNumRooms, 0.0f);
        q[static_cast<int>(c < observed.size / 2 ? left_ : right_)] = 1.0f;
        p.confidence[static_cast<size_t>(i)] = 0.8f;
      }
    }
    return p;
  }

 private:
  api::RoomType left_, right_;
};

// The robot in the middle of a seen hallway strip (x in [-2, 2], y in [-1,
// 1]) of an otherwise unknown 12 m map; a frontier at each end, the left one
// 6 m away by path, the right one 2 m. Only the EAM's belief about the
// unknown differs between the cases.
struct StripWorld {
  MapFrame frame;
  std::vector<Frontier> frontiers;
  ObjectMap objects;
  Rng rng{0};
  std::unique_ptr<eam::EnvironmentalAttributesMap> eam;

  explicit StripWorld(std::shared_ptr<const diffusion::Inpainter> inpainter) {
    frame = eam::testing::StripFrame();
    eam = std::make_unique<eam::EnvironmentalAttributesMap>(Eigen::Vector2d(-6.0, -6.0), 12.0, eam::EamConfig{},
                                                            nullptr, std::move(inpainter));
    eam::testing::SeeStrip(*eam, frame);
    eam->Predict(Eigen::Vector2d::Zero());
    frontiers = eam::testing::StripEnds(frame, 6.0, 2.0);
  }
  GoalContext Context(api::ObjectCategory target) {
    GoalContext c;
    c.target = target;
    c.pose = {0.0, 0.0, 0.0};
    c.map = &frame;
    c.frontiers = &frontiers;
    c.objects = &objects;
    c.rng = &rng;
    c.eam = eam.get();
    c.path_lengths = [this](const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& to) {
      std::vector<double> d;
      for (const Eigen::Vector2d& p : to) {
        // Along the strip: the left end is 6 m from the robot, the right 2 m.
        auto along = [](const Eigen::Vector2d& x) { return x.x() < 0.0 ? -3.0 * x.x() : x.x(); };
        const bool same_side = p.x() * from.x() >= 0.0;
        d.push_back(same_side ? std::abs(along(p) - along(from)) : along(p) + along(from));
      }
      return d;
    };
    return c;
  }
};

std::optional<size_t> ChoiceFor(StripWorld& w, api::ObjectCategory target, std::vector<rs::Request>* asked = nullptr) {
  auto embedded = rs::EmbeddedReasoner::Make({});
  rs::Reasoner* inner = embedded.get();
  auto reasoner = std::make_unique<rs::ScriptedReasoner>([inner, asked](const rs::Request& q) {
    if (asked) asked->push_back(q);
    return inner->Ask(q);
  });
  MhrConfig c;
  c.object_picks = 0;
  auto s = MakeMhrSelector(c, std::move(reasoner));
  s->Reset(target, 1);
  GoalContext ctx = w.Context(target);
  s->SearchPoint(ctx);
  return s->Choose(ctx);
}

// The map reaches the decision: changing only the predicted room types behind
// the two frontiers flips the choice, and for a toilet the farther frontier is
// chosen when the bathroom is predicted behind it.
TEST(MhrSelector, ThePredictedRoomsBehindTheFrontiersDecide) {
  StripWorld bath_left(std::make_shared<SplitInpainter>(api::RoomType::kBathroom, api::RoomType::kBedroom));
  StripWorld bath_right(std::make_shared<SplitInpainter>(api::RoomType::kBedroom, api::RoomType::kBathroom));
  std::vector<rs::Request> asked;
  EXPECT_EQ(ChoiceFor(bath_left, api::ObjectCategory::kToilet, &asked), std::optional<size_t>(0));
  EXPECT_EQ(ChoiceFor(bath_right, api::ObjectCategory::kToilet), std::optional<size_t>(1));
  // For a bed the bedroom side wins instead.
  EXPECT_EQ(ChoiceFor(bath_left, api::ObjectCategory::kBed), std::optional<size_t>(1));
  EXPECT_EQ(ChoiceFor(bath_right, api::ObjectCategory::kBed), std::optional<size_t>(0));
  // The request carried the regions behind: the bathroom's area on the left.
  ASSERT_EQ(asked.size(), 2u);  // commonsense, then the environment level
  const rs::Request& q = asked[1];
  ASSERT_EQ(q.candidates.size(), 2u);
  ASSERT_EQ(q.candidates[0].beyond.size(), static_cast<size_t>(api::kNumRoomTypes));
  EXPECT_GT(q.candidates[0].beyond[static_cast<int>(api::RoomType::kBathroom)], 5.0);
  EXPECT_EQ(q.candidates[1].beyond[static_cast<int>(api::RoomType::kBathroom)], 0.0);
  // The room vectors around the ends (seen and predicted cells within 1 m)
  // are mostly the seen hallway at both.
  for (const rs::Candidate& k : q.candidates) {
    ASSERT_EQ(k.rooms.size(), static_cast<size_t>(api::kNumRoomTypes));
    EXPECT_GT(k.rooms[static_cast<int>(api::RoomType::kHallway)], 0.3);
  }
}

// With the ground-truth room map (the privileged oracle of the positive
// controls), the choice goes to the frontier leading to the target's room.
TEST(MhrSelector, WithTheTrueRoomMapTheFrontierTowardTheTargetsRoomIsChosen) {
  for (bool bath_left : {true, false}) {
    SCOPED_TRACE(bath_left);
    StripWorld w(nullptr);
    w.eam->SetRoomOracle(
        [bath_left](const Eigen::Vector2d& p) {
          if (std::abs(p.y()) > 3.0) return -1;
          if (std::abs(p.x()) <= 2.0) return static_cast<int>(api::RoomType::kHallway);
          const bool left = p.x() < 0.0;
          return static_cast<int>(left == bath_left ? api::RoomType::kBathroom : api::RoomType::kLivingRoom);
        },
        /*unseen_too=*/true);
    EXPECT_EQ(ChoiceFor(w, api::ObjectCategory::kToilet), std::optional<size_t>(bath_left ? 0 : 1));
    EXPECT_EQ(ChoiceFor(w, api::ObjectCategory::kSofa), std::optional<size_t>(bath_left ? 1 : 0));
  }
}

// A furnished generated house and a start a third of the way through its
// navigable cells (the bed not in view at the start).
struct House {
  std::shared_ptr<const sim::SceneModel> scene;
  api::Pose start;
};
House GeneratedHouse() {
  scenes::Layout l = scenes::GenerateHouse(12);
  scenes::Furnish(l, 12);
  House h;
  h.scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  std::vector<cv::Point> cells;
  cv::findNonZero(h.scene->nav().navigable(), cells);
  const scenes::Vec2 p = h.scene->nav().spec().Center(cells[cells.size() / 3].x, cells[cells.size() / 3].y);
  h.start = {p.x(), p.y(), 0.3};
  return h;
}

// One eam-mhr episode looking for a bed: what it did.
struct EpisodeTrace {
  std::vector<api::Pose> poses;
  PolicyStats stats;
  double reasoning_s = 0.0;
  bool called_stop = false;
  double dtg = 0.0;  // geodesic to the nearest bed at the end
  std::string stop_reason;
};

EpisodeTrace RunEpisode(const House& h, const Params& params, uint64_t seed) {
  sim::Env env(h.scene, {});
  sim::Episode e;
  e.id = "t";
  e.start = h.start;
  e.target = api::ObjectCategory::kBed;
  api::Observation o = env.Reset(e);
  auto p = PolicyRegistry::Default().Make("eam-mhr", params);
  Task task;
  task.target = e.target;
  task.seed = seed;
  p->Reset(task, o);
  EpisodeTrace r;
  while (!env.done()) {
    o = env.Step(p->Act(o));
    r.poses.push_back(o.pose);
  }
  r.stats = p->stats();
  r.reasoning_s = p->part_times().reasoning;
  r.called_stop = env.called_stop();
  r.dtg = h.scene->nav().GeodesicToCategory(o.pose.x, o.pose.y, e.target);
  r.stop_reason = p->stop_reason();
  return r;
}

// eam-mhr takes the EAM's sampler (one step of 4 samples) and the model's
// answer on the seen cells, with its own call gap (50 frames, eam-frontier's
// 25), window (on the robot) and kept beliefs, chosen in navigation (docs/reasoning.md, "The one-step sampler in
// navigation"): its references' rows rest on these.
TEST(EamMhrPolicy, TakesTheEamsSamplerWithItsOwnCallGap) {
  auto defaults = [](const std::string& policy) {
    const PolicyEntry* e = PolicyRegistry::Default().Find(policy);
    EXPECT_NE(e, nullptr) << policy;
    std::map<std::string, double> d;
    if (!e) return d;
    for (const ParamSpec& p : e->params) {
      if (!p.default_value.is_text()) d[p.name] = p.default_value.number();
    }
    return d;
  };
  std::map<std::string, double> mhr = defaults("eam-mhr"), eam = defaults("eam-frontier");
  EXPECT_EQ(mhr["diffusion_steps"], 1);
  EXPECT_EQ(mhr["diffusion_samples"], 4);
  EXPECT_EQ(mhr["diffusion_min_gap"], 50);
  EXPECT_EQ(mhr["eam_seen_prediction"], 0.75);
  EXPECT_EQ(mhr["eam_window_on_robot"], 1);
  EXPECT_EQ(mhr["eam_keep_beliefs"], 1);
  EXPECT_EQ(eam["eam_window_on_robot"], 0);
  EXPECT_EQ(eam["eam_keep_beliefs"], 0);
  EXPECT_EQ(eam["diffusion_steps"], 1);
  EXPECT_EQ(eam["diffusion_samples"], 4);
  EXPECT_EQ(eam["diffusion_min_gap"], 25);
  EXPECT_EQ(eam["eam_seen_prediction"], 0.75);
  // A predicted type needs 0.3 of its vector (docs/eam.md, "Which predictions count"), for both.
  EXPECT_EQ(mhr["eam_min_prediction"], 0.3);
  EXPECT_EQ(eam["eam_min_prediction"], 0.3);
}

TEST(EamMhrPolicy, FindsTheBedThroughTheDoorAndRepeatsItself) {
  const scenes::Layout l = scenes::testing::TwoRooms();
  House h;
  h.scene = sim::SceneModel::FromLayout(l, scenes::BuildHouseMesh(l));
  h.start = {6.5, 2.0, 0.0};
  size_t steps[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const EpisodeTrace r = RunEpisode(h, {{"diffusion", 0}}, 1);
    // The benchmark's success rule: stop called within the success distance of a view point of a bed.
    bench::EpisodeOutcome out;
    out.called_stop = r.called_stop;
    out.final_distance = r.dtg;
    out.d0 = h.scene->nav().GeodesicToCategory(h.start.x, h.start.y, api::ObjectCategory::kBed);
    out.steps = static_cast<int>(r.poses.size());
    EXPECT_TRUE(bench::ComputeMetrics(out).success)
        << "stopped: " << r.stop_reason << " after " << r.poses.size() << " steps, dtg " << r.dtg;
    EXPECT_TRUE(r.stats.reasoning.active);
    EXPECT_EQ(r.stats.reasoning.failures, 0);
    steps[k] = r.poses.size();
  }
  EXPECT_EQ(steps[0], steps[1]);
}

// The embedded reasoner, counting the questions it is asked by kind.
std::map<rs::Question, int> asked;
class CountingReasoner final : public rs::Reasoner {
 public:
  explicit CountingReasoner(std::unique_ptr<rs::Reasoner> inner) : inner_(std::move(inner)) {}
  void Reset(uint64_t seed) override { inner_->Reset(seed); }
  rs::Reply Ask(const rs::Request& r) override {
    ++asked[r.question];
    return inner_->Ask(r);
  }
  std::string name() const override { return inner_->name(); }
  bool gives_chances() const override { return inner_->gives_chances(); }

 private:
  std::unique_ptr<rs::Reasoner> inner_;
};

TEST(EamMhrPolicy, AsksTheCommonsenseLevelOnceAndTheEnvironmentLevelInAHouseAndRepeatsItself) {
  if (!rs::Backends().Find("counting")) {
    rs::Backends().Add({"counting", "the embedded reasoner, counting its questions", {}, [](const api::Params& p) {
                          return std::unique_ptr<rs::Reasoner>(
                              std::make_unique<CountingReasoner>(rs::Backends().Get("embedded").make(p)));
                        }, false});
  }
  const House h = GeneratedHouse();
  std::vector<EpisodeTrace> runs;
  std::vector<std::map<rs::Question, int>> questions;
  for (int k = 0; k < 2; ++k) {
    asked.clear();
    runs.push_back(RunEpisode(h, {{"diffusion", 0}, {"reasoner", "counting"}}, 5));
    questions.push_back(asked);
    const PolicyStats& st = runs.back().stats;
    EXPECT_EQ(asked[rs::Question::kRooms], 1) << "the commonsense level, once an episode";
    EXPECT_GE(asked[rs::Question::kFrontiers], 1) << "the environment level";
    EXPECT_EQ(asked[rs::Question::kChooseText], 0);
    int total = 0;
    for (const auto& [q, n] : asked) total += n;
    EXPECT_EQ(st.reasoning.calls, total);
    EXPECT_EQ(st.reasoning.fallbacks, 0);
    EXPECT_EQ(st.reasoning.tokens, 0);  // the embedded reasoner reports none
  }
  EXPECT_EQ(questions[0], questions[1]);
  // The object level is not reached in this house's episodes (nor with seeds
  // 6-9): the reasoner's object question is tested in embedded_test; MHR's
  // object-level detours in an episode are not (left open in issue 33's note).
  EXPECT_EQ(runs[0].stats.reasoning.calls, runs[1].stats.reasoning.calls);
  ASSERT_EQ(runs[0].poses.size(), runs[1].poses.size());
  for (size_t i = 0; i < runs[0].poses.size(); ++i) EXPECT_EQ(runs[0].poses[i].x, runs[1].poses[i].x);
}

// A local chat-completions endpoint that ranks the listed candidates last
// first (not what the embedded reasoner says), as an MLLM would answer.
class ReverseEndpoint {
 public:
  ReverseEndpoint()
      : endpoint_([this](const httplib::Request& req, httplib::Response& res) {
          ++requests_;
          const nlohmann::json body = nlohmann::json::parse(req.body);
          const std::string text = body["messages"][1]["content"][0]["text"];
          std::vector<int> ids;
          static const std::regex line(R"(- (?:id|frontier|object) (\d+):)");
          for (std::sregex_iterator it(text.begin(), text.end(), line), end; it != end; ++it) ids.push_back(std::stoi((*it)[1]));
          nlohmann::json ranked = nlohmann::json::array();
          for (size_t i = 0; i < ids.size(); ++i) {
            ranked.push_back({{"id", ids[ids.size() - 1 - i]}, {"score", 0.9 * (1.0 - static_cast<double>(i) / ids.size())}});
          }
          const nlohmann::json content = {{"ranked", ranked}, {"reason", "the last listed first"}};
          res.set_content(rs::testing::Completion(content.dump(), 100, 20), "application/json");
        }) {}
  std::string url() const { return endpoint_.url(); }
  int requests() const { return requests_; }

 private:
  std::atomic<int> requests_{0};
  rs::testing::ChatEndpoint endpoint_;  // last: stopped before the counter goes
};

TEST(EamMhrPolicy, AnEpisodeAgainstAnEndpointIsRecordedAndReplayedIdenticallyOffline) {
  const House scene = GeneratedHouse();
  const std::filesystem::path cache = std::filesystem::temp_directory_path() / "zsn_mhr_replay" / "cache.jsonl";
  std::filesystem::remove_all(cache.parent_path());
  Params p = {{"diffusion", 0}, {"reasoner", "openai"}, {"llm_model", "reverse"}, {"llm_images", 1},
              {"reasoner_cache", cache.string()}, {"reasoner_cache_mode", "record"}};
  EpisodeTrace recorded;
  {
    ReverseEndpoint endpoint;
    p["llm_base_url"] = endpoint.url();
    recorded = RunEpisode(scene, p, 3);
    EXPECT_GT(endpoint.requests(), 1);
    EXPECT_EQ(endpoint.requests(), recorded.stats.reasoning.calls);
  }
  EXPECT_EQ(recorded.stats.reasoning.failures, 0);
  EXPECT_EQ(recorded.stats.reasoning.tokens, 120L * recorded.stats.reasoning.calls);
  // The endpoint is gone: replay-only answers every question from the file.
  p["llm_base_url"] = "http://127.0.0.1:1/v1";
  p["reasoner_cache_mode"] = "replay-only";
  const EpisodeTrace replayed = RunEpisode(scene, p, 3);
  EXPECT_EQ(replayed.stats.reasoning.cache_hits, replayed.stats.reasoning.calls);
  EXPECT_EQ(replayed.stats.reasoning.failures, 0);
  ASSERT_EQ(replayed.poses.size(), recorded.poses.size());
  for (size_t i = 0; i < replayed.poses.size(); ++i) {
    EXPECT_EQ(replayed.poses[i].x, recorded.poses[i].x);
    EXPECT_EQ(replayed.poses[i].y, recorded.poses[i].y);
    EXPECT_EQ(replayed.poses[i].yaw, recorded.poses[i].yaw);
  }
}

}  // namespace
}  // namespace zsn::agent
