#include "benchmark/harness/build_info.h"

#include <cstdio>
#include <regex>
#include <string>

#include <gtest/gtest.h>

namespace zsn::bench {
namespace {

std::string HeadRevision() {
  FILE* p = popen("git rev-parse --short=12 HEAD 2>/dev/null", "r");
  if (!p) return "";
  char buf[64] = {0};
  const bool read = std::fgets(buf, sizeof buf, p) != nullptr;
  pclose(p);
  std::string s = read ? buf : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

TEST(BuildInfo, TheRevisionIsTheCheckoutsAtBuildTime) {
  const std::string rev = GitRevision();
  ASSERT_TRUE(std::regex_match(rev, std::regex("[0-9a-f]{12}(-dirty)?|unknown"))) << rev;
  const std::string head = HeadRevision();
  if (head.empty()) GTEST_SKIP() << "not a git checkout: the revision is " << rev;
  // Built from this checkout (the tests run on what was just built): the same commit.
  EXPECT_EQ(rev.substr(0, 12), head) << "a binary built before the last commit (rebuild: cmake --build build)";
}

}  // namespace
}  // namespace zsn::bench
