#include "agent/diffusion/training/plan_pairs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace zsn::agent::diffusion {
namespace {

namespace fs = std::filesystem;

ObservedPlan Pair(const std::string& name, uint8_t room) {
  ObservedPlan p;
  p.plan = PlanGrid(8, kOutside);
  p.observed = PlanGrid(8, kUnknown);
  for (int c = 2; c < 6; ++c) p.plan.at(3, c) = room, p.observed.at(3, c) = c < 4 ? room : kUnknown;
  p.plan.at(0, 0) = kWall;
  p.observed.at(0, 0) = kWall;
  p.plan.name = p.observed.name = name;
  return p;
}

fs::path Temp(const std::string& name) { return fs::temp_directory_path() / ("zsn_pairs_" + name + "_" + std::to_string(::getpid())); }

TEST(PlanPairs, WrittenPairsReadBackAsTheyWere) {
  const fs::path f = Temp("roundtrip");
  const std::vector<ObservedPlan> pairs = {Pair("procgen-train/a:0@0.20", 3), Pair("r2v-train/b:1@0.45", 0)};
  WritePlanPairs(f.string(), pairs);
  const std::vector<ObservedPlan> back = ReadPlanPairs(f.string());
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].plan.name, pairs[i].plan.name);
    EXPECT_EQ(back[i].plan.cells, pairs[i].plan.cells);
    EXPECT_EQ(back[i].observed.cells, pairs[i].observed.cells);
    EXPECT_EQ(back[i].observed.size, 8);
  }
  EXPECT_EQ(back[1].observed.at(3, 5), kUnknown);
  WritePlanPairs(f.string(), {});
  EXPECT_TRUE(ReadPlanPairs(f.string()).empty());
  fs::remove(f);
}

TEST(PlanPairs, BadFilesAreErrorsNamingThem) {
  const fs::path f = Temp("bad");
  EXPECT_THROW(ReadPlanPairs(f.string()), Error);  // missing
  {
    std::ofstream(f) << "not pairs\n";
  }
  EXPECT_THROW(ReadPlanPairs(f.string()), FormatError);
  WritePlanPairs(f.string(), {Pair("a", 1)});
  fs::resize_file(f, fs::file_size(f) - 10);  // truncated
  try {
    ReadPlanPairs(f.string());
    ADD_FAILURE() << "a truncated file was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  ObservedPlan unknown_in_plan = Pair("b", 1);
  unknown_in_plan.plan.at(1, 1) = kUnknown;
  WritePlanPairs(f.string(), {unknown_in_plan});
  EXPECT_THROW(ReadPlanPairs(f.string()), FormatError);
  ObservedPlan mismatched = Pair("c", 1);
  mismatched.observed = PlanGrid(4, kUnknown);
  EXPECT_THROW(WritePlanPairs(f.string(), {mismatched}), Error);
  fs::remove(f);
}

}  // namespace
}  // namespace zsn::agent::diffusion
