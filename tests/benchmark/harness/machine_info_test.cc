#include "benchmark/harness/machine_info.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark/harness/runner.h"
#include "benchmark/harness/suite.h"
#include "scenes/layout/file_io.h"
#include "tests/benchmark/harness/tiny_dataset.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

TEST(MachineInfo, ReadsTheModelAndTheSimdFlags) {
  const nlohmann::json cpu = CpuFromCpuinfo(
      "processor\t: 0\nvendor_id\t: AuthenticAMD\nmodel name\t: AMD EPYC 7B13\n"
      "flags\t\t: fpu sse sse2 ssse3 fma sse4_1 sse4_2 avx f16c avx2 avx512f avx512bw rdrand\n"
      "processor\t: 1\nmodel name\t: other\nflags\t\t: fpu\n");
  EXPECT_EQ(cpu["model"], "AMD EPYC 7B13");
  EXPECT_EQ(cpu["simd_flags"], "fma sse4_1 sse4_2 avx avx2 avx512f avx512bw");
  EXPECT_EQ(CpuFromCpuinfo("")["model"], "unknown");
}

TEST(MachineInfo, SaysTheDispatchLevelsInForce) {
  const nlohmann::json m = MachineInfo();
  const std::string torch = m["dispatch"]["libtorch"];
  EXPECT_TRUE(torch == "NO AVX" || torch == "AVX2" || torch == "AVX512") << torch;  // libtorch's names
  EXPECT_TRUE(m["environment"].contains("ATEN_CPU_CAPABILITY"));
  EXPECT_GE(m["cpu"]["cores"].get<int>(), 1);
}

// The child of the next test: runs eam-mhr on the tiny houses into
// $ZSN_DISPATCH_OUT and writes MachineInfo() beside the rows.
TEST(DispatchLevels, DISABLED_Child) {
  const char* out = std::getenv("ZSN_DISPATCH_OUT");
  ASSERT_NE(out, nullptr);
  const fs::path dir(out);
  const Suite suite = ReadSuite((dir.parent_path() / "suite.toml").string());
  RunOptions o;
  o.workers = 1;
  o.out_dir = (dir / "rows").string();
  o.cache_dir = (dir.parent_path() / "cache").string();
  const RunReport r = RunSuite(suite, o);
  EXPECT_EQ(r.failures, 0);
  scenes::WriteFileAtomic((dir / "machine.json").string(), MachineInfo().dump());
}

bool Supports(const std::string& flags, const std::vector<std::string>& need) {
  std::istringstream in(flags);
  std::vector<std::string> have;
  for (std::string w; in >> w;) have.push_back(w);
  for (const std::string& n : need) {
    if (std::find(have.begin(), have.end(), n) == have.end()) return false;
  }
  return true;
}

// libtorch picks its CPU kernels once per process (ATEN_CPU_CAPABILITY lowers
// the level): each level this CPU has runs in a child process of its own, and
// every level gives byte-identical rows of the paper's agent (SBERT, the
// diffusion inpainter and the reasoner's tables all on libtorch).
TEST(DispatchLevels, RowsAreTheSameAtEveryLevelThisMachineHas) {
  const fs::path dir = fs::temp_directory_path() / ("zsn_dispatch_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  testdata::MakeTinyDataset(dir / "cache");
  scenes::WriteFileAtomic((dir / "suite.toml").string(), R"([suite]
name = "tiny-dispatch"
dataset = "tiny"
seed = 6
max_steps = 120

[[config]]
name = "eam-mhr"
policy = "eam-mhr"
)");
  const std::string flags = MachineInfo()["cpu"]["simd_flags"];
  std::vector<std::pair<std::string, std::string>> levels = {{"default", "NO AVX"}};  // (forced, libtorch's name)
  if (Supports(flags, {"avx2", "fma"})) levels.push_back({"avx2", "AVX2"});
  if (Supports(flags, {"avx512f", "avx512bw", "avx512vl", "avx512dq"})) levels.push_back({"avx512", "AVX512"});
  std::string reference;
  for (const auto& [level, name] : levels) {
    const fs::path out = dir / level;
    fs::create_directories(out);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::setenv("ATEN_CPU_CAPABILITY", level.c_str(), 1);
      ::setenv("ZSN_DISPATCH_OUT", out.c_str(), 1);
      ::execl("/proc/self/exe", "machine_info_test", "--gtest_filter=DispatchLevels.DISABLED_Child",
              "--gtest_also_run_disabled_tests", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << level << ": the child failed";
    const nlohmann::json machine = nlohmann::json::parse(scenes::ReadFile((out / "machine.json").string()));
    EXPECT_EQ(machine["dispatch"]["libtorch"], name) << "ATEN_CPU_CAPABILITY=" << level << " was not in force";
    const std::string rows = scenes::ReadFile((out / "rows" / "episodes.csv").string());
    EXPECT_GT(std::count(rows.begin(), rows.end(), '\n'), 2);
    if (reference.empty()) {
      reference = rows;
    } else {
      EXPECT_EQ(rows, reference) << "rows at " << level << " differ from those at " << levels.front().first;
    }
  }
  if (levels.size() < 3) {
    std::printf("[ note ] this CPU (%s) has %zu of the 3 dispatch levels; the others were not run\n", flags.c_str(),
                levels.size());
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace zsn::bench
