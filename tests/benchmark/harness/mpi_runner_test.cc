// zsonbench run --mpi under a real mpirun (OpenMPI, 3 ranks on this machine):
// the same files as worker threads, and a resume from cut partial files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "benchmark/harness/runner.h"
#include "benchmark/harness/suite.h"
#include "scenes/layout/file_io.h"
#include "tests/benchmark/harness/tiny_dataset.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

class MpiRunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("zsn_mpi_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    testdata::MakeTinyDataset(dir_ / "cache");
    scenes::WriteFileAtomic((dir_ / "suite.toml").string(), R"([suite]
name = "tiny"
dataset = "tiny"
seed = 4
max_steps = 40

[[config]]
name = "frontier"
policy = "frontier"

[[config]]
name = "random"
policy = "random"
)");
    RunOptions o;
    o.workers = 2;
    o.out_dir = (dir_ / "threads").string();
    o.cache_dir = (dir_ / "cache").string();
    o.progress = false;
    RunSuite(ReadSuite((dir_ / "suite.toml").string()), o);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Read(const std::string& folder, const std::string& file) {
    return scenes::ReadFile((dir_ / folder / file).string());
  }
  // mpirun -np `ranks` zsonbench run suite.toml --mpi --out dir_/out: its exit status.
  static int MpiRun(int ranks, const std::string& out, const std::string& extra = "") {
    const std::string command = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") +
                                ZSN_MPIEXEC + " -np " + std::to_string(ranks) + " --oversubscribe " + ZSN_CLI +
                                " run " + (dir_ / "suite.toml").string() + " --mpi --no-progress --cache " +
                                (dir_ / "cache").string() + " --out " + (dir_ / out).string() + " " + extra + " > " +
                                (dir_ / (out + ".log")).string() + " 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static fs::path dir_;
};
fs::path MpiRunnerTest::dir_;

TEST_F(MpiRunnerTest, ThreeRanksWriteTheFilesOfWorkerThreads) {
  ASSERT_EQ(MpiRun(3, "mpi"), 0) << Read("", "mpi.log");
  for (const char* f : {"episodes.csv", "summary.csv", "trajectories.jsonl", "paired.csv"}) {
    EXPECT_EQ(Read("mpi", f), Read("threads", f)) << f;
  }
  const nlohmann::json run = nlohmann::json::parse(Read("mpi", "run.json"));
  EXPECT_EQ(run.at("mpi_ranks"), 3);
  EXPECT_EQ(run.at("workers"), 2);  // rank 0 hands out rows, ranks 1 and 2 run them
  EXPECT_NE(run.at("mpi").get<std::string>().find("MPI"), std::string::npos);
  EXPECT_NE(Read("", "mpi.log").find("8 rows (8 run now, 0 resumed"), std::string::npos) << Read("", "mpi.log");
}

// A run cut after three rows (its partial files cut, the third row's line
// half written, as a crash leaves them) resumes under MPI: five rows run,
// and the files are the uninterrupted run's.
TEST_F(MpiRunnerTest, ResumesFromCutPartialFiles) {
  fs::create_directories(dir_ / "cut");
  fs::copy_file(dir_ / "threads" / "configs.json", dir_ / "cut" / "configs.json");
  for (const char* f : {"rows.partial.csv", "timing.partial.csv", "trajectories.partial.jsonl"}) {
    std::istringstream in(Read("threads", f));
    std::ofstream out(dir_ / "cut" / f, std::ios::binary);
    const bool header = std::string(f).find(".csv") != std::string::npos;
    std::string line;
    for (int i = 0; i < (header ? 3 : 2) && std::getline(in, line); ++i) out << line << "\n";
    std::getline(in, line);
    out << line.substr(0, line.size() / 2);  // a line cut by the crash
  }
  ASSERT_EQ(MpiRun(3, "cut"), 0) << Read("", "cut.log");
  EXPECT_NE(Read("", "cut.log").find("8 rows (6 run now, 2 resumed"), std::string::npos) << Read("", "cut.log");
  for (const char* f : {"episodes.csv", "summary.csv", "trajectories.jsonl"}) {
    EXPECT_EQ(Read("cut", f), Read("threads", f)) << f;
  }
}

// Rank 0's errors stop every rank: a changed configuration without --force.
TEST_F(MpiRunnerTest, ASettingsChangeStopsAllRanks) {
  fs::copy(dir_ / "threads", dir_ / "changed", fs::copy_options::recursive);
  nlohmann::json settings = nlohmann::json::parse(Read("changed", "configs.json"));
  settings["frontier"]["max_steps"] = 41;  // as if made under another max_steps
  scenes::WriteFileAtomic((dir_ / "changed" / "configs.json").string(), settings.dump(1) + "\n");
  EXPECT_NE(MpiRun(3, "changed"), 0);
  EXPECT_NE(Read("", "changed.log").find("--force"), std::string::npos) << Read("", "changed.log");
  EXPECT_EQ(MpiRun(2, "changed", "--force"), 0) << Read("", "changed.log");
  EXPECT_EQ(Read("changed", "episodes.csv"), Read("threads", "episodes.csv"));
}

TEST_F(MpiRunnerTest, ThreadsPerRankAreRefused) {
  EXPECT_NE(MpiRun(2, "threads-per-rank", "-j 2"), 0);
  EXPECT_NE(Read("", "threads-per-rank.log").find("start more ranks"), std::string::npos);
}

}  // namespace
}  // namespace zsn::bench
