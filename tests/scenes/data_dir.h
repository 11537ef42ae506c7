// Where the shared real data lives for tests: $ZSN_DATA, else ../shared/data
// beside the checkout. Tests that need it skip with the reason when absent.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace zsn::testing {

inline std::string SharedDataDir() {
  if (const char* env = std::getenv("ZSN_DATA")) return env;
  return "../shared/data";  // tests run from the repository root
}

inline bool HaveSharedData(const std::string& sub) {
  return std::filesystem::exists(std::filesystem::path(SharedDataDir()) / sub);
}

}  // namespace zsn::testing

#define ZSN_REQUIRE_SHARED_DATA(sub)                                                        \
  if (!::zsn::testing::HaveSharedData(sub))                                                 \
  GTEST_SKIP() << "shared data " << ::zsn::testing::SharedDataDir() << "/" << (sub)        \
               << " is absent (set ZSN_DATA to the data folder)"
