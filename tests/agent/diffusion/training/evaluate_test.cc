#include "agent/diffusion/training/evaluate.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/agent/diffusion/test_plans.h"

namespace zsn::agent::diffusion {
namespace {

// Knows the answer: the truth of the plan it was made for.
class Oracle : public Inpainter {
 public:
  explicit Oracle(const std::vector<PlanGrid>& plans) : plans_(plans) {}
  std::string name() const override { return "oracle"; }
  RoomPrediction Inpaint(const PlanGrid& obs) const override {
    std::array<double, kNumRooms> none{};
    none[0] = 1.0;
    RoomPrediction p = StartPrediction(obs, none);
    for (const PlanGrid& t : plans_) {
      if (t.name != obs.name) continue;
      for (size_t i = 0; i < t.cells.size(); ++i) {
        if (!IsRoom(t.cells[i])) continue;
        std::fill(p.at(static_cast<int>(i)), p.at(static_cast<int>(i)) + kNumRooms, 0.0f);
        p.at(static_cast<int>(i))[t.cells[i]] = 1.0f;
      }
    }
    return p;
  }

 private:
  std::vector<PlanGrid> plans_;
};

TEST(EvaluateInpainters, ScoresTheOracleOneAndAFillBelowIt) {
  std::vector<PlanGrid> plans = {Rasterize(testing::TwoRooms())};
  const Oracle oracle(plans);
  const std::unique_ptr<Inpainter> nearest = MakeNearestRoomFill();
  EvalOptions o;
  o.masks_per_plan = 4;
  const EvalReport r = EvaluateInpainters(plans, {&oracle, nearest.get()}, o);
  ASSERT_EQ(r.methods.size(), 2u);
  ASSERT_GE(r.cases.size(), 1u);
  EXPECT_DOUBLE_EQ(r.methods[0].accuracy, 1.0);
  EXPECT_DOUBLE_EQ(r.methods[0].pooled_accuracy, 1.0);
  EXPECT_LE(r.methods[1].accuracy, 1.0);
  for (const CaseResult& c : r.cases) {
    EXPECT_GE(c.fraction, c.target);
    EXPECT_GE(c.target, 0.2);
    EXPECT_LE(c.target, 0.6);
    EXPECT_EQ(c.correct[0], c.unknown_floor);
  }
  const auto [lo, hi] = PairedDifference(r, 0, 1);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(lo, hi);
  // The same seed gives the same cases.
  const EvalReport again = EvaluateInpainters(plans, {&oracle, nearest.get()}, o);
  ASSERT_EQ(again.cases.size(), r.cases.size());
  for (size_t i = 0; i < r.cases.size(); ++i) EXPECT_EQ(again.cases[i].correct, r.cases[i].correct);
}

// On the unobserved floor: the truth on the left half of the grid, a wrong
// room type on the right; it records what it was shown.
class LeftHalfOracle : public Inpainter {
 public:
  explicit LeftHalfOracle(const PlanGrid& plan) : plan_(plan) {}
  std::string name() const override { return "left-half"; }
  RoomPrediction Inpaint(const PlanGrid& obs) const override {
    shown.push_back(obs);
    std::array<double, kNumRooms> none{};
    none[0] = 1.0;
    RoomPrediction p = StartPrediction(obs, none);
    for (size_t i = 0; i < plan_.cells.size(); ++i) {
      if (!IsRoom(plan_.cells[i]) || IsRoom(obs.cells[i])) continue;
      // Unobserved floor: the truth on the left half, another room type on the right.
      const bool left = static_cast<int>(i) % plan_.size < plan_.size / 2;
      std::fill(p.at(static_cast<int>(i)), p.at(static_cast<int>(i)) + kNumRooms, 0.0f);
      p.at(static_cast<int>(i))[left ? plan_.cells[i] : (plan_.cells[i] + 1) % kNumRooms] = 1.0f;
    }
    return p;
  }
  mutable std::vector<PlanGrid> shown;

 private:
  PlanGrid plan_;
};

// EPP counted by hand from what the method was shown: the unobserved floor
// cells it got right (those of the left half) over the observed floor cells
// (the room cells of its input), averaged over the cases.
TEST(EvaluateInpainters, EppIsTheRightUnobservedFloorOverTheObservedFloor) {
  const PlanGrid plan = Rasterize(testing::TwoRooms());
  const LeftHalfOracle half(plan);
  EvalOptions o;
  o.masks_per_plan = 5;
  const EvalReport r = EvaluateInpainters({plan}, {&half}, o);
  ASSERT_EQ(half.shown.size(), r.cases.size());
  ASSERT_GE(r.cases.size(), 2u);
  double epp = 0.0;
  for (const PlanGrid& shown : half.shown) {
    int observed = 0, right = 0;
    for (size_t i = 0; i < plan.cells.size(); ++i) {
      if (!IsRoom(plan.cells[i])) continue;
      if (IsRoom(shown.cells[i])) {
        ++observed;
      } else if (static_cast<int>(i) % plan.size < plan.size / 2) {
        ++right;
      }
    }
    ASSERT_GT(observed, 0);
    epp += static_cast<double>(right) / observed;
  }
  EXPECT_NEAR(r.methods[0].epp, epp / half.shown.size(), 1e-12);
  EXPECT_GT(r.methods[0].epp, 0.0);
}

TEST(EvaluateInpainters, BadOptionsAreErrors) {
  std::vector<PlanGrid> plans = {Rasterize(testing::TwoRooms())};
  const std::unique_ptr<Inpainter> nearest = MakeNearestRoomFill();
  EvalOptions o;
  o.min_fraction = 0.7;
  o.max_fraction = 0.6;
  EXPECT_THROW(EvaluateInpainters(plans, {nearest.get()}, o), Error);
  EXPECT_THROW(EvaluateInpainters(plans, {}, EvalOptions{}), Error);
  EXPECT_EQ(FractionBin(0.2), 0);
  EXPECT_EQ(FractionBin(0.35), 1);
  EXPECT_EQ(FractionBin(0.65), 3);
}

}  // namespace
}  // namespace zsn::agent::diffusion
