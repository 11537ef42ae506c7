#include "agent/eam/training/visual_train.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace zsn::agent::eam {
namespace {

std::vector<VisualSample> Samples() {
  // Houses given out of name order, two frames each.
  std::vector<VisualSample> s;
  for (const char* house : {"h-c", "h-a", "h-d", "h-b", "h-c", "h-a", "h-d", "h-b"}) {
    VisualSample v;
    v.house = house;
    v.room = static_cast<int>(s.size());
    s.push_back(v);
  }
  return s;
}

TEST(HoldOutHouses, TheLastHousesInNameOrderChooseTheEpoch) {
  std::vector<VisualSample> train = Samples(), held;
  HoldOutHouses(train, 2, &held);
  ASSERT_EQ(train.size(), 4u);
  ASSERT_EQ(held.size(), 4u);
  for (const VisualSample& s : train) EXPECT_TRUE(s.house == "h-a" || s.house == "h-b") << s.house;
  for (const VisualSample& s : held) EXPECT_TRUE(s.house == "h-c" || s.house == "h-d") << s.house;
  // The frames keep their order within each part.
  std::vector<int> kept_order, held_order;
  for (const VisualSample& s : train) kept_order.push_back(s.room);
  for (const VisualSample& s : held) held_order.push_back(s.room);
  EXPECT_EQ(kept_order, (std::vector<int>{1, 3, 5, 7}));
  EXPECT_EQ(held_order, (std::vector<int>{0, 2, 4, 6}));
}

TEST(HoldOutHouses, AllButOneHouseMayBeHeldOut) {
  std::vector<VisualSample> train = Samples(), held;
  HoldOutHouses(train, 3, &held);
  ASSERT_EQ(train.size(), 2u);
  for (const VisualSample& s : train) EXPECT_EQ(s.house, "h-a");
  EXPECT_EQ(held.size(), 6u);
}

TEST(HoldOutHouses, NoneHeldOutKeepsEverythingAndTooManyIsAnError) {
  std::vector<VisualSample> train = Samples(), held;
  HoldOutHouses(train, 0, &held);
  EXPECT_EQ(train.size(), 8u);
  EXPECT_TRUE(held.empty());
  EXPECT_THROW(HoldOutHouses(train, 4, &held), Error);
  EXPECT_THROW(HoldOutHouses(train, -1, &held), Error);
  EXPECT_EQ(train.size(), 8u);
}

}  // namespace
}  // namespace zsn::agent::eam
