// The command finds what it ships (models, prompts, tables, priors, recipes,
// suites) from any working folder: run from a temporary folder out of the
// build tree, and installed (cmake --install) with the source tree left out.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "scenes/layout/file_io.h"

namespace zsn {
namespace {

namespace fs = std::filesystem;

class AnywhereTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("zsn_anywhere_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // `command` run in dir_/work with `exe`, its output in `log`; the exit status.
  static int Run(const std::string& exe, const std::string& args, const std::string& log, const std::string& env = "") {
    const std::string command = "cd " + (dir_ / "work").string() + " && " + env + " ZSN_CACHE=" +
                                (dir_ / "cache").string() + " " + exe + " " + args + " > " + (dir_ / log).string() +
                                " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string Log(const std::string& log) { return scenes::ReadFile((dir_ / log).string()); }
  // Every step that reads a shipped file: the commonsense tables and prompts,
  // a recipe and the furniture priors, every model of the EAM and MHR.
  static void EveryShippedFile(const std::string& exe, const std::string& env, const std::string& tag) {
    ASSERT_EQ(Run(exe, "reason --target toilet --show-prompt", tag + "-reason.log", env), 0) << Log(tag + "-reason.log");
    EXPECT_NE(Log(tag + "-reason.log").find("bathroom"), std::string::npos) << Log(tag + "-reason.log");
    ASSERT_EQ(Run(exe, "scenes build quick --limit 1", tag + "-build.log", env), 0) << Log(tag + "-build.log");
    ASSERT_EQ(Run(exe, "episodes make quick --per-scene 1", tag + "-episodes.log", env), 0) << Log(tag + "-episodes.log");
    ASSERT_EQ(Run(exe, "episodes run quick --policy eam-mhr --param room_classifier=sbert --limit 1", tag + "-run.log", env), 0)
        << Log(tag + "-run.log");
    EXPECT_NE(Log(tag + "-run.log").find("eam-mhr on 1 episodes"), std::string::npos) << Log(tag + "-run.log");
  }
  static fs::path dir_;
};
fs::path AnywhereTest::dir_;

TEST_F(AnywhereTest, FromAnotherFolder) { EveryShippedFile(ZSN_CLI, "", "build-tree"); }

TEST_F(AnywhereTest, InstalledWithoutTheSourceTree) {
  const fs::path prefix = dir_ / "prefix";
  const std::string install = std::string(ZSN_CMAKE) + " --install " + ZSN_BUILD_DIR + " --prefix " + prefix.string() +
                              " > " + (dir_ / "install.log").string() + " 2>&1";
  ASSERT_EQ(std::system(install.c_str()), 0) << Log("install.log");
  ASSERT_TRUE(fs::exists(prefix / "bin" / "zsonbench"));
  ASSERT_TRUE(fs::exists(prefix / "share" / "zsonbench" / "agent" / "sbert" / "models" / "rooms" / "config.json"));
  fs::remove_all(dir_ / "cache");
  EveryShippedFile((prefix / "bin" / "zsonbench").string(), "ZSN_IGNORE_SOURCE_TREE=1", "installed");
  // Without the install's share folder, the same command fails, naming the file it wanted.
  fs::rename(prefix / "share", prefix / "elsewhere");
  EXPECT_NE(Run((prefix / "bin" / "zsonbench").string(), "reason --target toilet", "missing.log", "ZSN_IGNORE_SOURCE_TREE=1"), 0);
  EXPECT_NE(Log("missing.log").find("agent/reasoning/"), std::string::npos) << Log("missing.log");
  // ZSN_HOME points anywhere.
  EXPECT_EQ(Run((prefix / "bin" / "zsonbench").string(), "reason --target toilet", "home.log",
                "ZSN_IGNORE_SOURCE_TREE=1 ZSN_HOME=" + (prefix / "elsewhere" / "zsonbench").string()),
            0)
      << Log("home.log");
}

}  // namespace
}  // namespace zsn
