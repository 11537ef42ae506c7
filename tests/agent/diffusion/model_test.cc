#include "agent/diffusion/model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

#include <unistd.h>

#include "agent/diffusion/observation.h"
#include "agent/diffusion/training/train.h"
#include "agent/sbert/safetensors.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "tests/agent/diffusion/test_plans.h"

namespace zsn::agent::diffusion {
namespace {

namespace fs = std::filesystem;
using testing::Paint;

// Tests run beside each other: one libtorch thread.
[[maybe_unused]] const bool kOneThread = [] {
  SetDiffusionThreads(1);
  return true;
}();

constexpr uint8_t kBed = static_cast<uint8_t>(api::RoomType::kBedroom);
constexpr uint8_t kKitchen = static_cast<uint8_t>(api::RoomType::kKitchen);

ModelConfig Small() {
  ModelConfig c;
  c.size = 16;
  c.patch = 2;
  c.base_channels = 16;
  c.mults = {1, 2};
  c.timesteps = 100;
  return c;
}

// A 16-cell plan: bedroom west, wall with a door, kitchen east, outside ring.
PlanGrid Plan() {
  PlanGrid g(16, kOutside);
  Paint(g, 1, 15, 1, 15, kWall);
  Paint(g, 2, 14, 2, 8, kBed);
  Paint(g, 2, 14, 9, 14, kKitchen);
  Paint(g, 7, 9, 8, 9, kDoor);
  g.name = "plan";
  return g;
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("zsn_diffusion_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void ExpectSame(const RoomPrediction& a, const RoomPrediction& b) {
  ASSERT_EQ(a.prob.size(), b.prob.size());
  for (size_t i = 0; i < a.prob.size(); ++i) ASSERT_FLOAT_EQ(a.prob[i], b.prob[i]) << i;
}

TEST(DiffusionModel, SavesAndLoadsTheSameNetwork) {
  const fs::path dir = TempDir("save");
  std::shared_ptr<const DiffusionModel> m = DiffusionModel::Create(Small(), 3);
  m->Save(dir.string());
  std::shared_ptr<const DiffusionModel> back = DiffusionModel::Load(dir.string());
  EXPECT_EQ(back->parameters(), m->parameters());
  EXPECT_EQ(back->config().patch, 2);
  PlanGrid obs = Plan();
  Paint(obs, 0, 16, 9, 16, kUnknown);
  SamplerOptions s{3, 2, 2, 5};
  ExpectSame(MakeDiffusionInpainter(m, s)->Inpaint(obs), MakeDiffusionInpainter(back, s)->Inpaint(obs));
  fs::remove_all(dir);
}

TEST(DiffusionModel, BadCheckpointsAreErrorsNamingTheProblem) {
  const fs::path dir = TempDir("bad");
  DiffusionModel::Create(Small(), 0)->Save(dir.string());
  const std::string weights = (dir / "model.safetensors").string();
  sbert::TensorMap t = sbert::ReadSafetensors(weights);
  sbert::TensorMap missing = t;
  missing.erase("out.weight");
  sbert::WriteSafetensors(weights, missing);
  try {
    DiffusionModel::Load(dir.string());
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("out.weight"), std::string::npos) << e.what();
  }
  sbert::TensorMap wrong = t;
  wrong["in.weight"].shape[0] += 1;
  wrong["in.weight"].data.resize(wrong["in.weight"].numel());
  sbert::WriteSafetensors(weights, wrong);
  EXPECT_THROW(DiffusionModel::Load(dir.string()), FormatError);
  sbert::WriteSafetensors(weights, t);
  EXPECT_NO_THROW(DiffusionModel::Load(dir.string()));
  scenes::WriteFileAtomic((dir / "config.json").string(), "{\"model_type\": \"zsn-floorplan-ddpm\", \"size\": 16}");
  EXPECT_THROW(DiffusionModel::Load(dir.string()), FormatError);
  scenes::WriteFileAtomic((dir / "config.json").string(), "{not json");
  EXPECT_THROW(DiffusionModel::Load(dir.string()), FormatError);
  EXPECT_THROW(DiffusionModel::Load((dir / "nowhere").string()), IoError);
  ModelConfig odd = Small();
  odd.size = 18;  // not divisible by patch 2 halved once
  EXPECT_THROW(DiffusionModel::Create(odd, 0), FormatError);
  fs::remove_all(dir);
}

TEST(DiffusionInpainter, OneStepIsTheDefaultAndMoreSamplesAverageMoreNoise) {
  // One step (the default) is the network's answer at the noisiest level,
  // averaged over the samples' noise draws (docs/diffusion.md "One step"; the
  // shipped model's test checks what that level does).
  std::shared_ptr<const DiffusionModel> m = DiffusionModel::Create(Small(), 1);
  EXPECT_EQ(SamplerOptions{}.steps, 1);
  PlanGrid obs = Plan();
  Paint(obs, 0, 16, 9, 16, kUnknown);
  EXPECT_NE(MakeDiffusionInpainter(m, SamplerOptions{1, 1, 3, 9})->Inpaint(obs).prob,
            MakeDiffusionInpainter(m, SamplerOptions{1, 1, 4, 9})->Inpaint(obs).prob);
}

TEST(DiffusionInpainter, KeepsTheObservationAndGivesDistributions) {
  std::shared_ptr<const DiffusionModel> m = DiffusionModel::Create(Small(), 1);
  const std::unique_ptr<Inpainter> inp = MakeDiffusionInpainter(m, SamplerOptions{4, 2, 3, 9});
  PlanGrid obs = Plan();
  Paint(obs, 0, 16, 9, 16, kUnknown);
  const RoomPrediction p = inp->Inpaint(obs);
  ASSERT_EQ(p.size, 16);
  for (int i = 0; i < 256; ++i) {
    ASSERT_NEAR(std::accumulate(p.at(i), p.at(i) + kNumRooms, 0.0f), 1.0f, 1e-4);
    if (IsRoom(obs.cells[i])) {
      ASSERT_EQ(p.Argmax(i), obs.cells[i]);
      ASSERT_FLOAT_EQ(p.confidence[i], 1.0f);
    }
  }
  // The model's own answer on every cell, observed ones included: a
  // distribution per cell, the same as the inpainting where it was unknown.
  ASSERT_EQ(p.model.size(), 256u * kNumRooms);
  ASSERT_EQ(p.model_floor.size(), 256u);
  for (int i = 0; i < 256; ++i) {
    const float* q = p.model.data() + static_cast<size_t>(i) * kNumRooms;
    ASSERT_NEAR(std::accumulate(q, q + kNumRooms, 0.0f), 1.0f, 1e-4);
    ASSERT_GE(p.model_floor[i], 0.0f);
    ASSERT_LE(p.model_floor[i], 1.0f + 1e-5f);
    if (obs.cells[i] == kUnknown) {
      for (int k = 0; k < kNumRooms; ++k) ASSERT_FLOAT_EQ(q[k], p.at(i)[k]);
      ASSERT_FLOAT_EQ(p.model_floor[i], p.floor[i]);
    }
  }
  // On observed cells it is the network's own answer, not the observation copied.
  bool answers = false;
  for (int i = 0; i < 256 && !answers; ++i) {
    if (IsRoom(obs.cells[i])) answers = p.model[static_cast<size_t>(i) * kNumRooms + obs.cells[i]] < 0.99f;
  }
  EXPECT_TRUE(answers);
  ExpectSame(p, inp->Inpaint(obs));  // seeded
  // The observation reaches the U-Net: without it the answer differs.
  const RoomPrediction blind = MakeRepaintOnlyInpainter(m, SamplerOptions{4, 2, 3, 9})->Inpaint(obs);
  EXPECT_NE(blind.prob, p.prob);
  EXPECT_EQ(MakeRepaintOnlyInpainter(m)->name(), "diffusion-repaint-only");
  // Nothing unknown: the observation; nothing known: still distributions.
  const RoomPrediction full = inp->Inpaint(Plan());
  EXPECT_EQ(full.Argmax(3 * 16 + 3), kBed);
  const RoomPrediction none = inp->Inpaint(PlanGrid(16, kUnknown));
  EXPECT_NEAR(std::accumulate(none.at(0), none.at(0) + kNumRooms, 0.0f), 1.0f, 1e-4);
  EXPECT_THROW(inp->Inpaint(PlanGrid(kGridSize, kUnknown)), FormatError);
  EXPECT_THROW(MakeDiffusionInpainter(m, SamplerOptions{0, 1, 1, 0})->Inpaint(obs), Error);
}

TEST(TrainDiffusion, LearnsAPlanAndInpaintsItsHiddenHalf) {
  // Trained on one plan (in its eight turns and shifts), the model must give
  // back the kitchen behind the door from the bedroom half.
  TrainOptions o;
  o.steps = 200;
  o.batch = 8;
  o.lr = 3e-3;
  o.log_every = 50;
  std::vector<std::string> lines;
  const TrainResult r = TrainDiffusion({Plan()}, {}, Small(), o, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(r.curve.size(), 4u);
  EXPECT_LT(r.curve.back().loss, 0.5 * r.curve.front().loss);
  EXPECT_EQ(lines.size(), 4u);
  std::shared_ptr<const DiffusionModel> m(r.model.get(), [](const DiffusionModel*) {});
  PlanGrid obs = Plan();
  Paint(obs, 0, 16, 10, 16, kUnknown);
  const RoomPrediction p = MakeDiffusionInpainter(m, SamplerOptions{10, 2, 4, 0})->Inpaint(obs);
  int hidden = 0, right = 0;
  const PlanGrid truth = Plan();
  for (int i = 0; i < 256; ++i) {
    if (obs.cells[i] != kUnknown || !IsRoom(truth.cells[i])) continue;
    ++hidden;
    right += p.Argmax(i) == truth.cells[i];
  }
  EXPECT_GT(right, 0.8 * hidden) << right << " of " << hidden;
  // Bad training input.
  EXPECT_THROW(TrainDiffusion({}, {}, Small(), o, [](const std::string&) {}), Error);
  EXPECT_THROW(TrainDiffusion({PlanGrid(8, kOutside)}, {}, Small(), o, [](const std::string&) {}), FormatError);
}

TEST(TrainDiffusion, PairsOfTheAgentsMapsTeachItWhatLiesBehindWhatTheAgentSaw) {
  // The agent calls the bedroom an office (a wrong type, no walls, no door)
  // and has not seen the kitchen: trained on that pair alone (turned, not
  // shifted) the model puts the kitchen behind the office, without RePaint
  // forcing the observed cells. (An inpainter keeps the observed cells as
  // given; the model's answer there is not returned.)
  ObservedPlan pair;
  pair.plan = Plan();
  pair.observed = PlanGrid(16, kUnknown);
  const uint8_t office = static_cast<uint8_t>(api::RoomType::kOffice);
  for (int r = 2; r < 14; ++r) {
    for (int c = 2; c < 8; ++c) pair.observed.at(r, c) = office;
  }
  TrainOptions o;
  o.steps = 200;
  o.batch = 8;
  o.lr = 3e-3;
  o.log_every = 100;
  o.pair_share = 1.0;
  const TrainResult r = TrainDiffusion({Plan()}, {}, Small(), o, [](const std::string&) {}, {pair});
  std::shared_ptr<const DiffusionModel> m(r.model.get(), [](const DiffusionModel*) {});
  SamplerOptions so{10, 1, 4, 0};
  so.replace_known = false;
  const RoomPrediction p = MakeDiffusionInpainter(m, so)->Inpaint(pair.observed);
  int hidden = 0, kitchen = 0, floor = 0, outside = 0, outside_floor = 0;
  for (int i = 0; i < 256; ++i) {
    if (pair.observed.cells[i] != kUnknown) continue;
    if (pair.plan.cells[i] == kKitchen) ++hidden, kitchen += p.Argmax(i) == kKitchen, floor += p.floor[i] > 0.5f;
    if (pair.plan.cells[i] == kOutside) ++outside, outside_floor += p.floor[i] > 0.5f;
  }
  EXPECT_GT(kitchen, 0.8 * hidden) << kitchen << " of " << hidden;
  EXPECT_GT(floor, 0.8 * hidden) << floor << " of " << hidden;  // a room there...
  EXPECT_LT(outside_floor, 0.2 * outside) << outside_floor << " of " << outside;  // ...and none outside the house
  // A share of pairs without pairs, or a share out of [0, 1], is an error.
  EXPECT_THROW(TrainDiffusion({Plan()}, {}, Small(), o, [](const std::string&) {}), Error);
  o.pair_share = 1.5;
  EXPECT_THROW(TrainDiffusion({Plan()}, {}, Small(), o, [](const std::string&) {}, {pair}), Error);
}

TEST(TrainDiffusion, FineTuningStartsFromTheSavedWeights) {
  TrainOptions o;
  o.steps = 150;
  o.batch = 8;
  o.lr = 3e-3;
  o.log_every = 50;
  const TrainResult first = TrainDiffusion({Plan()}, {}, Small(), o, [](const std::string&) {});
  const fs::path dir = TempDir("init");
  first.model->Save(dir.string(), {});
  o.init = dir.string();
  o.steps = 50;
  const TrainResult tuned = TrainDiffusion({Plan()}, {}, Small(), o, [](const std::string&) {});
  // Its first losses are those of a trained model, far below a fresh one's.
  EXPECT_LT(tuned.curve.front().loss, 0.5 * first.curve.front().loss);
  ModelConfig wider = Small();
  wider.base_channels = 32;
  EXPECT_THROW(TrainDiffusion({Plan()}, {}, wider, o, [](const std::string&) {}), Error);
  fs::remove_all(dir);
}

TEST(ShiftWithinMargin, MovesThePlanButNeverOffTheGrid) {
  const PlanGrid g = Plan();
  const PlanGrid s = ShiftWithinMargin(g, 5, -5);  // the margin is one cell
  EXPECT_EQ(s.Count(kBed), g.Count(kBed));
  EXPECT_EQ(s.Count(kWall), g.Count(kWall));
  EXPECT_EQ(s.at(2, 1), kWall);  // moved down 1, left 1
  EXPECT_EQ(ShiftWithinMargin(g, 0, 0).cells, g.cells);
}

}  // namespace
}  // namespace zsn::agent::diffusion
