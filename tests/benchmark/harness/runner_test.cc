#include "benchmark/harness/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "benchmark/harness/build_info.h"
#include "benchmark/harness/plots.h"
#include "benchmark/harness/results.h"
#include "benchmark/harness/show.h"
#include "benchmark/harness/suite.h"
#include "benchmark/harness/suite_run.h"
#include "tests/benchmark/harness/tiny_dataset.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

class RunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("zsn_runner_" + std::to_string(::getpid()));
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
name = "random-close"
policy = "random"
[config.params]
stop_distance = 0.5
)");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Read(const std::string& folder, const std::string& file) {
    return scenes::ReadFile((dir_ / folder / file).string());
  }
  static std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  RunOptions Options(const std::string& out, int workers) {
    RunOptions o;
    o.workers = workers;
    o.out_dir = (dir_ / out).string();
    o.cache_dir = (dir_ / "cache").string();
    return o;
  }
  static fs::path dir_;
};
fs::path RunnerTest::dir_;

TEST_F(RunnerTest, OneAndTwoWorkersGiveIdenticalRows) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  const RunReport a = RunSuite(suite, Options("j1", 1));
  const RunReport b = RunSuite(suite, Options("j2", 2));
  EXPECT_EQ(a.rows, 8);  // 2 configurations x 4 episodes
  EXPECT_EQ(a.failures, 0);
  const std::string ca = scenes::ReadFile((dir_ / "j1" / "episodes.csv").string());
  EXPECT_EQ(ca, scenes::ReadFile((dir_ / "j2" / "episodes.csv").string()));
  EXPECT_EQ(scenes::ReadFile((dir_ / "j1" / "summary.csv").string()),
            scenes::ReadFile((dir_ / "j2" / "summary.csv").string()));
  EXPECT_NE(ca.find("random-close,random,stop_distance=0.500000,"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "j1" / "run.json"));
  EXPECT_TRUE(fs::exists(dir_ / "j1" / "timing.csv"));
}

// The paper's agent and ESC too (the EAM, its diffusion sampling, the
// reasoner, the TSP): one and two workers give byte-identical rows.
TEST_F(RunnerTest, OneAndTwoWorkersGiveIdenticalRowsForEamMhrAndEsc) {
  scenes::WriteFileAtomic((dir_ / "agents.toml").string(), R"([suite]
name = "tiny-agents"
dataset = "tiny"
seed = 4
max_steps = 60

[[config]]
name = "eam-mhr"
policy = "eam-mhr"

[[config]]
name = "esc"
policy = "esc"
)");
  const Suite suite = ReadSuite((dir_ / "agents.toml").string());
  const RunReport a = RunSuite(suite, Options("agents-j1", 1));
  const RunReport b = RunSuite(suite, Options("agents-j2", 2));
  EXPECT_EQ(a.rows, 8);
  EXPECT_EQ(a.failures, 0);
  EXPECT_EQ(b.failures, 0);
  const std::string rows = Read("agents-j1", "episodes.csv");
  EXPECT_EQ(rows, Read("agents-j2", "episodes.csv"));
  EXPECT_EQ(Read("agents-j1", "trajectories.jsonl"), Read("agents-j2", "trajectories.jsonl"));
  // Both policies ran their own parts: eam-mhr has a room map (SUC) and reasoner calls.
  const CsvTable t = ParseCsvTable(rows, "episodes.csv");
  int eam_rows = 0;
  for (const auto& r : t.rows) {
    if (r[t.Need("config")] != "eam-mhr") continue;
    ++eam_rows;
    EXPECT_FALSE(r[t.Need("suc")].empty());
    EXPECT_FALSE(r[t.Need("reasoner_calls")].empty());
  }
  EXPECT_EQ(eam_rows, 4);
}

// seeds = [4, 9]: every episode twice, ids "<id>@s4" and "<id>@s9"; the rows
// under seed 4 are the suite's own rows with seed = 4 (the same seed column,
// steps and scores; only the id differs), those under 9 carry 9 ^ fnv1a64(id).
TEST_F(RunnerTest, SeedsRunEveryEpisodeUnderEachSeed) {
  scenes::WriteFileAtomic((dir_ / "seeds.toml").string(), R"([suite]
name = "tiny-seeds"
dataset = "tiny"
seed = 4
seeds = [4, 9]
max_steps = 40

[[config]]
name = "frontier"
policy = "frontier"

[[config]]
name = "random-close"
policy = "random"
[config.params]
stop_distance = 0.5
)");
  const Suite suite = ReadSuite((dir_ / "seeds.toml").string());
  const RunReport r = RunSuite(suite, Options("seeds", 2));
  EXPECT_EQ(r.rows, 16);
  RunSuite(ReadSuite((dir_ / "suite.toml").string()), Options("seeds-base", 1));  // seed = 4, no seeds
  const CsvTable seeded = ParseCsvTable(Read("seeds", "episodes.csv"), "seeds");
  const CsvTable base = ParseCsvTable(Read("seeds-base", "episodes.csv"), "seeds-base");
  const int id = seeded.Need("episode_id"), seed = seeded.Need("seed"), config = seeded.Need("config");
  int under4 = 0, under9 = 0;
  for (const auto& row : seeded.rows) {
    const auto [file_id, s] = SplitSeededEpisodeId(row[id]);
    ASSERT_TRUE(s.has_value()) << row[id];
    EXPECT_EQ(std::stoull(row[seed]), *s ^ scenes::Fnv1a64(file_id));
    if (*s == 9) {
      ++under9;
      continue;
    }
    ++under4;
    bool found = false;
    for (auto b : base.rows) {
      if (b[config] != row[config] || b[id] != file_id) continue;
      b[id] = row[id];
      EXPECT_EQ(b, row);
      found = true;
    }
    EXPECT_TRUE(found) << row[id];
  }
  EXPECT_EQ(under4, 8);
  EXPECT_EQ(under9, 8);
  // A house's seeds are pooled: the summary counts 2 houses.
  const CsvTable summary = ParseCsvTable(Read("seeds", "summary.csv"), "summary");
  EXPECT_EQ(summary.rows.front()[summary.Need("houses")], "2");
  EXPECT_EQ(summary.rows.front()[summary.Need("n")], "8");
}

TEST(RunnerSeeds, SeededIdsSplitBack) {
  EXPECT_EQ(SeededEpisodeId("h:3", 12), "h:3@s12");
  EXPECT_EQ(SplitSeededEpisodeId("h:3@s12").first, "h:3");
  EXPECT_EQ(SplitSeededEpisodeId("h:3@s12").second, std::optional<uint64_t>(12));
  EXPECT_FALSE(SplitSeededEpisodeId("h:3").second.has_value());
  EXPECT_FALSE(SplitSeededEpisodeId("h@sx").second.has_value());
  Suite s;
  s.seed = 5;
  EXPECT_EQ(RowSeed(s, "h:3"), 5 ^ scenes::Fnv1a64("h:3"));
  EXPECT_EQ(RowSeed(s, "h:3@s7"), 5 ^ scenes::Fnv1a64("h:3@s7"));  // no seeds: an id as it is
  s.seeds = {7};
  EXPECT_EQ(RowSeed(s, "h:3@s7"), 7 ^ scenes::Fnv1a64("h:3"));
}

// No decision depends on time: with two other processes burning both cores,
// one and two workers still give the same rows as an unloaded run (longer
// episodes than the other tests, so the agents plan and replan many times).
TEST_F(RunnerTest, RowsDoNotDependOnTheMachinesLoad) {
  scenes::WriteFileAtomic((dir_ / "long.toml").string(), R"([suite]
name = "tiny-long"
dataset = "tiny"
seed = 4
max_steps = 150

[[config]]
name = "frontier"
policy = "frontier"

[[config]]
name = "random"
policy = "random"
)");
  const Suite suite = ReadSuite((dir_ / "long.toml").string());
  RunSuite(suite, Options("quiet", 1));
  std::vector<pid_t> burners;
  for (int i = 0; i < 2; ++i) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      volatile unsigned long x = 0;
      for (;;) x = x + 1;  // burn a core until killed
    }
    burners.push_back(pid);
  }
  RunSuite(suite, Options("loaded-j1", 1));
  RunSuite(suite, Options("loaded-j2", 2));
  for (pid_t pid : burners) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  const std::string quiet = Read("quiet", "episodes.csv");
  EXPECT_EQ(Lines(quiet).size(), 9u);
  EXPECT_EQ(quiet, Read("loaded-j1", "episodes.csv"));
  EXPECT_EQ(quiet, Read("loaded-j2", "episodes.csv"));
  EXPECT_EQ(Read("quiet", "trajectories.jsonl"), Read("loaded-j2", "trajectories.jsonl"));
}

TEST_F(RunnerTest, ResumesWithoutRedoingRows) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  const RunReport first = RunSuite(suite, Options("resume", 1));
  EXPECT_EQ(first.ran, 8);
  const std::string before = scenes::ReadFile((dir_ / "resume" / "episodes.csv").string());
  // A crash that lost the last two rows: cut them from the partial file.
  const std::string partial = (dir_ / "resume" / "rows.partial.csv").string();
  std::string text = scenes::ReadFile(partial);
  for (int k = 0; k < 2; ++k) text.erase(text.rfind('\n', text.size() - 2) + 1);
  // ... and left half of the next row written.
  text += "frontier,frontier,,tiny-1:1,tiny-1.sce";
  scenes::WriteFileAtomic(partial, text);
  const RunReport again = RunSuite(suite, Options("resume", 2));
  EXPECT_EQ(again.resumed, 6);
  EXPECT_EQ(again.ran, 2);
  EXPECT_EQ(scenes::ReadFile((dir_ / "resume" / "episodes.csv").string()), before);
  // The cut piece is gone from the partial file: a second crash and resume
  // (a row and a trajectory cut this time) still end with the same files.
  EXPECT_EQ(scenes::ReadFile(partial).find("tiny-1.sce\n"), std::string::npos);
  const std::string trajectories = scenes::ReadFile((dir_ / "resume" / "trajectories.jsonl").string());
  text = scenes::ReadFile(partial);
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  text += "random-close,random,stop_distance=0.500000,tiny-1";
  scenes::WriteFileAtomic(partial, text);
  const std::string tpartial = (dir_ / "resume" / "trajectories.partial.jsonl").string();
  std::string t = scenes::ReadFile(tpartial);
  t.erase(t.rfind('\n', t.size() - 2) + 1);
  t += "{\"config\":\"random-close\",\"episode_id\":\"tiny-1:1\",\"poses\":[[1.0,";
  scenes::WriteFileAtomic(tpartial, t);
  const RunReport third = RunSuite(suite, Options("resume", 1));
  EXPECT_EQ(third.ran, 1);
  EXPECT_EQ(scenes::ReadFile((dir_ / "resume" / "episodes.csv").string()), before);
  EXPECT_EQ(scenes::ReadFile((dir_ / "resume" / "trajectories.jsonl").string()), trajectories);
  const RunReport fourth = RunSuite(suite, Options("resume", 1));
  EXPECT_EQ(fourth.ran, 0);
  EXPECT_EQ(scenes::ReadFile((dir_ / "resume" / "episodes.csv").string()), before);
}

// Rows written by a build before the last columns were added (issue 32's
// decisions and rooms before the target) resume: the results have the whole
// header, the old rows' new cells empty.
TEST_F(RunnerTest, RowsOfAnOlderBuildResumeWithTheNewColumnsEmpty) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  RunSuite(suite, Options("older", 1));
  const CsvTable fresh = ReadCsvTable((dir_ / "older" / "episodes.csv").string());
  for (const auto& row : fresh.rows) EXPECT_NE(row[fresh.Need("decisions")], "");  // filled by this build
  const std::string partial = (dir_ / "older" / "rows.partial.csv").string();
  std::string old;
  for (const std::string& line : Lines(scenes::ReadFile(partial))) {
    old += line.substr(0, line.rfind(',', line.rfind(',', line.rfind(',') - 1) - 1)) + "\n";
  }
  ASSERT_NE(old.find("rooms_to_target\n"), std::string::npos);
  scenes::WriteFileAtomic(partial, old);
  const RunReport again = RunSuite(suite, Options("older", 1));
  EXPECT_EQ(again.ran, 0);
  const CsvTable episodes = ReadCsvTable((dir_ / "older" / "episodes.csv").string());
  ASSERT_EQ(episodes.rows.size(), 8u);
  for (const char* column : {"decisions", "decisions_unlike_nearest", "rooms_before_target"}) {
    const int c = episodes.Need(column);
    for (const auto& row : episodes.rows) EXPECT_EQ(row[c], "") << column;
  }
  const CsvTable decisions = ReadCsvTable((dir_ / "older" / "decisions.csv").string());
  EXPECT_FALSE(decisions.rows.empty());
  for (const auto& row : decisions.rows) EXPECT_EQ(row[decisions.Need("unlike_nearest")], "");
}

// The estimate printed before a run: a guess per policy and d0 for a new
// folder; once half the rows are there, their mean times for the rest (the
// line says which).
TEST_F(RunnerTest, TheEstimateUsesTheRowsAlreadyThere) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  RunOptions o = Options("estimate", 1);
  {
    SuiteRun fresh(suite, o);
    fresh.Prepare();
    const std::string line = fresh.EstimateLine(2);
    EXPECT_NE(line.find("tiny: 8 rows to run (0 resumed), estimated "), std::string::npos) << line;
    EXPECT_NE(line.find("with 2 workers (a guess per policy and d0"), std::string::npos) << line;
  }
  RunSuite(suite, o);
  // Keep the first two rows of each configuration (episodes.csv order).
  for (const char* name : {"rows.partial.csv", "timing.partial.csv", "trajectories.partial.jsonl"}) {
    const std::vector<std::string> lines = Lines(Read("estimate", name));
    const bool header = std::string(name) != "trajectories.partial.jsonl";
    std::string kept = header ? lines[0] + "\n" : "";
    int per_config[2] = {0, 0};
    for (size_t i = header ? 1 : 0; i < lines.size(); ++i) {
      const int c = lines[i].rfind("frontier", 0) == 0 || lines[i].find("\"frontier\"") != std::string::npos ? 0 : 1;
      if (per_config[c]++ < 2) kept += lines[i] + "\n";
    }
    scenes::WriteFileAtomic((dir_ / "estimate" / name).string(), kept);
  }
  SuiteRun half(suite, o);
  half.Prepare();
  const std::string line = half.EstimateLine(1);
  EXPECT_NE(line.find("4 rows to run (4 resumed)"), std::string::npos) << line;
  EXPECT_NE(line.find("(from the times of the rows already here)"), std::string::npos) << line;
}

// kill -9 three times during a run with two workers (the run kills itself
// once 2, 4 and 6 of the 8 rows are on disk, wherever the other worker is
// then), and run again: the files are those of a run never interrupted.
TEST_F(RunnerTest, KilledThreeTimesThenResumedIsTheUninterruptedRun) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  RunOptions whole = Options("unkilled", 2);
  whole.progress = false;
  RunSuite(suite, whole);
  fs::remove_all(dir_ / "killed");
  const fs::path rows = dir_ / "killed" / "rows.partial.csv";
  auto rows_on_disk = [&] {
    if (!fs::exists(rows)) return 0;
    return std::max(0, static_cast<int>(Lines(scenes::ReadFile(rows.string())).size()) - 1);
  };
  int kills = 0;
  for (const int at : {2, 4, 6}) {
    const int before = rows_on_disk();
    ASSERT_LT(before, at);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      RunOptions o = Options("killed", 2);
      o.progress = false;
      o.after_row = [before, at](int written) {
        if (before + written >= at) ::kill(::getpid(), SIGKILL);
      };
      try {
        RunSuite(suite, o);
      } catch (...) {
        ::_exit(2);
      }
      ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    kills += WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    EXPECT_EQ(rows_on_disk(), at);  // killed under the writers' lock: no other row got in
  }
  EXPECT_EQ(kills, 3);
  RunOptions last = Options("killed", 2);
  last.progress = false;
  const RunReport r = RunSuite(suite, last);
  EXPECT_EQ(r.rows, 8);
  for (const char* f : {"episodes.csv", "summary.csv", "paired.csv", "trajectories.jsonl"}) {
    EXPECT_EQ(Read("killed", f), Read("unkilled", f)) << f;
  }
}

// A failed append (a full disk: /dev/full) is an error naming the file, not a lost row.
TEST_F(RunnerTest, AFullDiskIsAnErrorNotALostRow) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path dir = dir_ / "full";
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "rows.partial.csv");
  PartialWriter writer(dir.string());
  try {
    writer.Append("a,row", "a,timing", "{}");
    ADD_FAILURE() << "the append to a full disk went unnoticed";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("rows.partial.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("space"), std::string::npos) << e.what();
  }
}

// A configuration may be named "config": its rows are rows, not headers, on resume too.
TEST_F(RunnerTest, AConfigurationNamedConfigIsNotAHeader) {
  scenes::WriteFileAtomic((dir_ / "named.toml").string(), R"([suite]
name = "named"
dataset = "tiny"
seed = 4
max_steps = 20
limit = 2

[[config]]
name = "config"
policy = "frontier"
)");
  const Suite suite = ReadSuite((dir_ / "named.toml").string());
  const RunReport first = RunSuite(suite, Options("named", 1));
  EXPECT_EQ(first.ran, 2);
  const std::string before = Read("named", "episodes.csv");
  // A paired.csv left by a bigger suite run into this folder before.
  scenes::WriteFileAtomic((dir_ / "named" / "paired.csv").string(), "config,reference\nold,config\n");
  const RunReport again = RunSuite(suite, Options("named", 1));
  EXPECT_EQ(again.resumed, 2);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(Read("named", "episodes.csv"), before);
  EXPECT_EQ(Lines(before).size(), 3u);
  EXPECT_FALSE(fs::exists(dir_ / "named" / "paired.csv"));  // one configuration: nothing to pair, nothing stale
}

// Rows are kept on resume only when made under the settings of now: a changed
// flag stops the run naming what changed; --force reruns just those rows.
TEST_F(RunnerTest, AChangedConfigurationStopsTheRunOrRerunsWithForce) {
  const std::string base = R"([suite]
name = "changed"
dataset = "tiny"
seed = 4
max_steps = 20
limit = 2

[[config]]
name = "frontier"
policy = "frontier"

[[config]]
name = "random-close"
policy = "random"
[config.params]
stop_distance = 0.5
)";
  const std::string path = (dir_ / "changed.toml").string();
  scenes::WriteFileAtomic(path, base);
  const RunReport first = RunSuite(ReadSuite(path), Options("changed", 1));
  EXPECT_EQ(first.ran, 4);
  const std::vector<std::string> before = Lines(Read("changed", "episodes.csv"));
  // The record: every declared parameter, defaults filled in, and the data.
  const nlohmann::json recorded = nlohmann::json::parse(Read("changed", "configs.json"));
  EXPECT_DOUBLE_EQ(recorded["frontier"]["params"]["turn_penalty"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(recorded["random-close"]["params"]["stop_distance"].get<double>(), 0.5);
  EXPECT_EQ(recorded["frontier"]["max_steps"], 20);
  EXPECT_EQ(recorded["frontier"]["dataset"]["fnv1a64"].get<std::string>().size(), 16u);
  EXPECT_EQ(recorded["frontier"]["builds"], nlohmann::json::array({GitRevision()}));  // the build that made its rows
  EXPECT_TRUE(first.warnings.empty());
  const nlohmann::json run = nlohmann::json::parse(Read("changed", "run.json"));
  EXPECT_EQ(run["settings"], recorded);
  // The libraries that make the rows, each with a version.
  for (const char* lib : {"bullet", "ompl", "octomap", "assimp", "libtorch", "opencv"}) {
    const std::string v = run["versions"].value(lib, std::string());
    EXPECT_FALSE(v.empty()) << lib;
    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(v[0])) && v.find('.') != std::string::npos) << lib << ": " << v;
  }
  EXPECT_NE(run["versions"].value("opengl", std::string()).find("Mesa"), std::string::npos) << run["versions"].dump();
  // paired.csv: the second configuration against the first (the default reference) on both episodes.
  const std::vector<std::string> paired = Lines(Read("changed", "paired.csv"));
  ASSERT_EQ(paired.size(), 2u);
  EXPECT_EQ(paired[0].rfind("config,reference,n,sr_diff,", 0), 0u) << paired[0];
  EXPECT_EQ(paired[1].rfind("random-close,frontier,2,", 0), 0u) << paired[1];

  std::string edited = base;
  edited.replace(edited.find("stop_distance = 0.5"), 19, "stop_distance = 0.8");
  scenes::WriteFileAtomic(path, edited);
  try {
    RunSuite(ReadSuite(path), Options("changed", 1));
    ADD_FAILURE() << "resumed rows made under other settings";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("configuration 'random-close' (2 rows):"), std::string::npos) << what;
    EXPECT_NE(what.find("params.stop_distance: 0.5 -> 0.8"), std::string::npos) << what;
    EXPECT_EQ(what.find("configuration 'frontier'"), std::string::npos) << what;
    EXPECT_NE(what.find("--force"), std::string::npos) << what;
  }
  EXPECT_EQ(Lines(Read("changed", "episodes.csv")), before);  // nothing touched

  RunOptions force = Options("changed", 2);
  force.force = true;
  const RunReport rerun = RunSuite(ReadSuite(path), force);
  EXPECT_EQ(rerun.dropped, 2);
  EXPECT_EQ(rerun.resumed, 2);
  EXPECT_EQ(rerun.ran, 2);
  const std::vector<std::string> after = Lines(Read("changed", "episodes.csv"));
  ASSERT_EQ(after.size(), before.size());
  EXPECT_EQ(after[1], before[1]);  // frontier's rows kept as they were
  EXPECT_EQ(after[2], before[2]);
  EXPECT_NE(after[3].find("stop_distance=0.800000"), std::string::npos) << after[3];
  // Recorded now: the same suite resumes everything.
  const RunReport again = RunSuite(ReadSuite(path), Options("changed", 1));
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.resumed, 4);

  // A suite-wide limit changes every configuration's rows; a folder from
  // before the record is refused too.
  edited.replace(edited.find("max_steps = 20"), 14, "max_steps = 25");
  scenes::WriteFileAtomic(path, edited);
  try {
    RunSuite(ReadSuite(path), Options("changed", 1));
    ADD_FAILURE() << "resumed rows of another max_steps";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("configuration 'frontier' (2 rows):\n    max_steps: 20 -> 25"), std::string::npos)
        << e.what();
  }
  fs::remove(dir_ / "changed" / "configs.json");
  try {
    RunSuite(ReadSuite(path), Options("changed", 1));
    ADD_FAILURE() << "resumed rows of unknown settings";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not recorded"), std::string::npos) << e.what();
  }
}

// The code revision is not a setting: a resumed run keeps rows an older build
// made, and says so when one configuration's rows come from two builds.
TEST_F(RunnerTest, RowsOfTwoBuildsInOneConfigurationAreSaid) {
  Suite suite = ReadSuite((dir_ / "suite.toml").string());
  suite.limit = 1;
  const RunReport first = RunSuite(suite, Options("builds", 1));
  EXPECT_TRUE(first.warnings.empty());
  // As if an older build had made them.
  nlohmann::json recorded = nlohmann::json::parse(Read("builds", "configs.json"));
  for (auto& [name, record] : recorded.items()) record["builds"] = {"0123456789ab"};
  scenes::WriteFileAtomic((dir_ / "builds" / "configs.json").string(), recorded.dump(1));
  const RunReport same = RunSuite(suite, Options("builds", 1));  // nothing to run: nothing mixed
  EXPECT_EQ(same.ran, 0);
  EXPECT_TRUE(same.warnings.empty());
  suite.limit = 2;
  const RunReport more = RunSuite(suite, Options("builds", 1));
  EXPECT_GT(more.ran, 0);
  ASSERT_EQ(more.warnings.size(), suite.configs.size());
  EXPECT_NE(more.warnings[0].find("0123456789ab, " + std::string(GitRevision())), std::string::npos) << more.warnings[0];
  EXPECT_NE(more.warnings[0].find("--out"), std::string::npos) << more.warnings[0];
  const nlohmann::json now = nlohmann::json::parse(Read("builds", "configs.json"));
  EXPECT_EQ(now[suite.configs[0].name]["builds"], nlohmann::json::array({"0123456789ab", GitRevision()}));
  // The settings are unchanged: nothing was dropped.
  EXPECT_EQ(more.dropped, 0);
}

TEST_F(RunnerTest, BadSuitesStopBeforeAnyWork) {
  auto error = [&](const std::string& text) {
    scenes::WriteFileAtomic((dir_ / "bad.toml").string(), text);
    try {
      const Suite s = ReadSuite((dir_ / "bad.toml").string());
      RunSuite(s, Options("bad", 1));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("[suite]\nname='x'\ndataset='tiny'\ncolour=1\n[[config]]\nname='a'\npolicy='frontier'\n")
                .find("suite: unknown key 'colour'"), std::string::npos);
  EXPECT_NE(error("[suite]\nname='x'\ndataset='tiny'\n[[config]]\nname='a'\npolicy='teleport'\n").find("unknown policy \"teleport\""),
            std::string::npos);
  EXPECT_NE(error("[suite]\nname='x'\ndataset='tiny'\n[[config]]\nname='a'\npolicy='frontier'\n[config.params]\nwarp=1\n")
                .find("has no parameter 'warp'"), std::string::npos);
  EXPECT_NE(error("[suite]\nname='x'\ndataset='nowhere'\n[[config]]\nname='a'\npolicy='frontier'\n").find("no data set 'nowhere'"),
            std::string::npos);
  EXPECT_NE(error("[suite]\nname='x'\ndataset='tiny'\nreference='b'\n[[config]]\nname='a'\npolicy='frontier'\n")
                .find("suite.reference: no configuration named 'b'"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "episodes.csv"));
}

TEST_F(RunnerTest, ShardsMergeIntoTheRowsOfOneRun) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  const RunReport whole = RunSuite(suite, Options("whole", 2));
  std::vector<std::string> dirs;
  int rows = 0;
  for (int k = 1; k <= 3; ++k) {
    RunOptions o = Options("shard" + std::to_string(k), 1);
    o.shard_index = k;
    o.shard_count = 3;
    const RunReport r = RunSuite(suite, o);
    EXPECT_EQ(r.rows + r.missing, 8);
    rows += r.rows;
    dirs.push_back(r.out_dir);
  }
  EXPECT_EQ(rows, whole.rows);  // the shards split the rows, none twice
  // Merged in any order: the same files as one run.
  const MergeReport m = MergeResults(suite, {dirs[2], dirs[0], dirs[1]}, (dir_ / "merged").string());
  EXPECT_EQ(m.written.rows, 8);
  EXPECT_EQ(m.written.missing, 0);
  for (const char* f : {"episodes.csv", "summary.csv", "trajectories.jsonl"}) EXPECT_EQ(Read("merged", f), Read("whole", f)) << f;
  // The builds of the shards' rows: one build here, so one.
  EXPECT_EQ(nlohmann::json::parse(Read("merged", "configs.json"))["frontier"]["builds"],
            nlohmann::json::array({GitRevision()}));
  // Two shards of three: the rows there are, and how many are missing.
  const MergeReport part = MergeResults(suite, {dirs[0], dirs[1]}, (dir_ / "part").string());
  EXPECT_GT(part.written.missing, 0);
  EXPECT_EQ(part.written.rows + part.written.missing, 8);
  // A run into the partly merged folder fills in the rest.
  const RunReport fill = RunSuite(suite, Options("part", 2));
  EXPECT_EQ(fill.ran, part.written.missing);
  EXPECT_EQ(Read("part", "episodes.csv"), Read("whole", "episodes.csv"));

  // A shard of another suite is refused, naming the key.
  std::string other = scenes::ReadFile((dir_ / "suite.toml").string());
  other.replace(other.find("seed = 4"), 8, "seed = 5");
  scenes::WriteFileAtomic((dir_ / "other.toml").string(), other);
  try {
    MergeResults(ReadSuite((dir_ / "other.toml").string()), dirs, (dir_ / "merged2").string());
    ADD_FAILURE() << "merged shards of another suite";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("suite.seed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MergeResults(suite, {(dir_ / "nowhere").string()}, (dir_ / "merged3").string()), Error);
  // The merged folder records the shards' settings; a shard run under other
  // settings of a configuration is refused, naming it.
  EXPECT_EQ(nlohmann::json::parse(Read("merged", "configs.json")), nlohmann::json::parse(Read("whole", "configs.json")));
  nlohmann::json tampered = nlohmann::json::parse(Read("shard2", "configs.json"));
  tampered["frontier"]["params"]["turn_penalty"] = 0.5;
  scenes::WriteFileAtomic((dir_ / "shard2" / "configs.json").string(), tampered.dump());
  try {
    MergeResults(suite, dirs, (dir_ / "merged4").string());
    ADD_FAILURE() << "merged shards run under other settings";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("configuration 'frontier' was run under other settings"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("params.turn_penalty: 0.4 -> 0.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseShard("3/2"), Error);
  EXPECT_THROW(ParseShard("1-2"), Error);
  EXPECT_EQ(ParseShard("2/4"), std::make_pair(2, 4));
}

TEST_F(RunnerTest, TimingByPartAndTrajectoriesPerRow) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  RunSuite(suite, Options("parts", 1));
  const auto timing = Lines(Read("parts", "timing.csv"));
  ASSERT_EQ(timing.size(), 9u);
  EXPECT_EQ(timing[0], kTimingHeader);
  const auto rows = Lines(Read("parts", "episodes.csv"));
  const auto trajectories = Lines(Read("parts", "trajectories.jsonl"));
  ASSERT_EQ(trajectories.size(), 8u);
  for (size_t i = 1; i < timing.size(); ++i) {
    const auto t = SplitCsvLine(timing[i]);
    ASSERT_EQ(t.size(), 14u);
    const double perception = std::stod(t[8]), mapping = std::stod(t[9]), planning = std::stod(t[10]);
    const double eam = std::stod(t[11]), reasoning = std::stod(t[12]);
    EXPECT_EQ(eam, 0.0);        // frontier keeps no EAM
    EXPECT_EQ(reasoning, 0.0);  // and asks no reasoner
    EXPECT_GT(std::stod(t[7]), 0.0);  // the simulator's detector
    EXPECT_GE(perception, 0.0);       // the agent's: passing the observation's detections on
    EXPECT_GT(mapping, 0.0);
    EXPECT_GT(planning, 0.0);
    // (planning is what is left of the agent's time: the parts add up to it by construction, unchecked)
    EXPECT_GT(std::stod(t[5]) + std::stod(t[6]), 0.0);  // physics, render
    // One pose per step and the start; the first is the episode's start.
    const auto row = SplitCsvLine(rows[i]);
    const nlohmann::json j = nlohmann::json::parse(trajectories[i - 1]);
    EXPECT_EQ(j.at("config"), row[0]);
    EXPECT_EQ(j.at("episode_id"), row[3]);
    EXPECT_EQ(j.at("poses").size(), static_cast<size_t>(std::stoi(row[10]) + 1));
  }
}

// An episode's video: a frame per pose, the first-person view beside the map.
TEST_F(RunnerTest, AnEpisodeVideoHasAFramePerPose) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  RunSuite(suite, Options("video", 1));
  ShowOptions so;
  so.cache_dir = (dir_ / "cache").string();
  so.config = "frontier";
  so.video = true;
  const std::vector<std::string> row = SplitCsvLine(Lines(Read("video", "episodes.csv"))[1]);
  std::string video;
  ShowEpisode((dir_ / "video").string(), row[3], so, nullptr, &video);
  ASSERT_TRUE(fs::exists(video)) << video;
  EXPECT_EQ(video.substr(video.size() - 4), ".mp4");
  cv::VideoCapture in(video);
  ASSERT_TRUE(in.isOpened());
  int frames = 0;
  cv::Mat frame, first, last;
  while (in.read(frame)) {
    if (frames++ == 0) first = frame.clone();
    last = frame.clone();
  }
  EXPECT_EQ(frames, std::stoi(row[10]) + 1);  // the start and one pose a step
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.cols % 2, 0);
  EXPECT_EQ(first.rows % 2, 0);
  // The first-person half is rendered (not the white background), the map half
  // shows the robot's marker (orange, within the codec's error).
  const cv::Scalar view = cv::mean(first(cv::Rect(0, 0, first.rows * 4 / 3, first.rows)));
  EXPECT_LT(view[0] + view[1] + view[2], 3 * 250.0);
  int marker = 0;
  for (int y = 0; y < last.rows; ++y) {
    for (int x = first.rows * 4 / 3; x < last.cols; ++x) {
      const cv::Vec3b p = last.at<cv::Vec3b>(y, x);
      marker += std::abs(p[0] - 0) < 40 && std::abs(p[1] - 120) < 40 && p[2] > 200;
    }
  }
  EXPECT_GT(marker, 10);
  EXPECT_FALSE(fs::exists(video + ".tmp.mp4"));
}

TEST_F(RunnerTest, AFailingEpisodeIsARowAndTheSuiteGoesOn) {
  std::string text = scenes::ReadFile((dir_ / "suite.toml").string());
  text.replace(text.find("max_steps"), 0, "episodes = \"bad.jsonl.gz\"\n");
  scenes::WriteFileAtomic((dir_ / "bad_episode.toml").string(), text);
  const RunReport r = RunSuite(ReadSuite((dir_ / "bad_episode.toml").string()), Options("bad_episode", 2));
  EXPECT_EQ(r.rows, 8);
  EXPECT_EQ(r.failures, 2);  // the bad episode in each configuration
  int failed = 0;
  for (const std::string& line : Lines(Read("bad_episode", "episodes.csv"))) {
    const auto f = SplitCsvLine(line);
    if (f[0] == "config" || f[19].rfind("error: ", 0) != 0) continue;  // other failures have a reason of the list
    ++failed;
    EXPECT_NE(f[19].find("start"), std::string::npos) << f[19];
    EXPECT_EQ(f[12], "0");
    EXPECT_EQ(f[15], f[9]);  // DTG = d0: it went nowhere
  }
  EXPECT_EQ(failed, 2);
  // Every failed row has one reason, every success none; failures.csv counts them per configuration.
  const CsvTable rows = ParseCsvTable(Read("bad_episode", "episodes.csv"), "episodes.csv");
  const int success = rows.Need("success"), reason = rows.Need("failure_reason"), config = rows.Need("config");
  std::map<std::pair<std::string, std::string>, int> counted;
  for (const auto& f : rows.rows) {
    EXPECT_EQ(f[success] == "1", f[reason].empty()) << f[reason];
    if (!f[reason].empty()) ++counted[{f[config], f[reason].rfind("error", 0) == 0 ? "error" : f[reason]}];
  }
  const CsvTable failures = ParseCsvTable(Read("bad_episode", "failures.csv"), "failures.csv");
  int listed = 0;
  for (const auto& f : failures.rows) {
    const int k = std::stoi(f[failures.Need("episodes")]);
    listed += k;
    const auto it = counted.find({f[0], f[1]});
    EXPECT_EQ(k, it == counted.end() ? 0 : it->second) << f[0] << " " << f[1];
  }
  int all = 0;
  for (const auto& [key, k] : counted) all += k;
  EXPECT_EQ(listed, all);
  EXPECT_GE(all, 2);
}

TEST_F(RunnerTest, PlotsAndEpisodePictures) {
  const Suite suite = ReadSuite((dir_ / "suite.toml").string());
  RunSuite(suite, Options("pictures", 2));
  const PlotReport p = WritePlots((dir_ / "pictures").string());
  // The data behind the bars: one line per configuration, in percent.
  const auto bars = Lines(Read("pictures/plots", "sr_spl.dat"));
  ASSERT_EQ(bars.size(), 3u);
  EXPECT_EQ(bars[1].rfind("\"frontier\" ", 0), 0u);
  EXPECT_EQ(bars[2].rfind("\"random-close\" ", 0), 0u);
  EXPECT_TRUE(fs::exists(dir_ / "pictures" / "plots" / "spl_d0.gp"));
  if (!p.note.empty()) {
    GTEST_SKIP() << p.note;
  }
  ASSERT_EQ(p.files.size(), 4u);
  for (const std::string& f : p.files) {
    const std::string bytes = scenes::ReadFile(f);
    if (f.size() > 4 && f.substr(f.size() - 4) == ".png") {
      EXPECT_EQ(bytes.substr(1, 3), "PNG") << f;
      EXPECT_EQ(cv::imread(f).cols, 960) << f;
    } else {
      EXPECT_NE(bytes.find("<svg"), std::string::npos) << f;
    }
  }

  // An episode's picture: the trajectory's colour is in it.
  ShowOptions so;
  so.cache_dir = (dir_ / "cache").string();
  so.config = "frontier";
  const std::string id = SplitCsvLine(Lines(Read("pictures", "episodes.csv"))[1])[3];
  const cv::Mat img = cv::imread(ShowEpisode((dir_ / "pictures").string(), id, so));
  ASSERT_FALSE(img.empty());
  int path_pixels = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) path_pixels += img.at<cv::Vec3b>(y, x) == cv::Vec3b(160, 60, 0);
  }
  EXPECT_GT(path_pixels, 20);
  so.config.clear();  // two configurations ran it: which?
  try {
    ShowEpisode((dir_ / "pictures").string(), id, so);
    ADD_FAILURE() << "no error without --config";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--config"), std::string::npos);
  }
  EXPECT_THROW(ShowEpisode((dir_ / "pictures").string(), "no-such-episode", so), Error);
}

// An EAM policy's rows carry SUC and EPP, others leave them empty; its room
// map at a step is drawn by replaying the row.
TEST_F(RunnerTest, EamRowsAreScoredAndTheirRoomMapIsDrawn) {
  scenes::WriteFileAtomic((dir_ / "eam.toml").string(), R"([suite]
name = "tiny-eam"
dataset = "tiny"
seed = 4
max_steps = 40
limit = 2

[[config]]
name = "frontier"
policy = "frontier"

[[config]]
name = "eam"
policy = "eam-frontier"
[config.params]
diffusion_samples = 1
diffusion_steps = 2

[[config]]
name = "mhr"
policy = "eam-mhr"
[config.params]
diffusion = 0
)");
  const Suite suite = ReadSuite((dir_ / "eam.toml").string());
  RunSuite(suite, Options("eam", 1));
  const auto rows = Lines(Read("eam", "episodes.csv"));
  ASSERT_EQ(rows.size(), 7u);
  // The room maps' plot: a bar pair per configuration with a room map, none for frontier.
  WritePlots((dir_ / "eam").string());
  ASSERT_TRUE(fs::exists(dir_ / "eam" / "plots" / "suc_epp.dat")) << Read("eam", "summary.csv");
  const std::string room_bars = Read("eam", "plots/suc_epp.dat");
  EXPECT_NE(room_bars.find("\"mhr\""), std::string::npos) << room_bars;
  EXPECT_EQ(room_bars.find("\"frontier\""), std::string::npos) << room_bars;
  EXPECT_TRUE(fs::exists(dir_ / "eam" / "plots" / "suc_epp.png"));
  const auto header = SplitCsvLine(rows[0]);
  const size_t suc = std::find(header.begin(), header.end(), "suc") - header.begin();
  ASSERT_LT(suc, header.size());
  const size_t calls = std::find(header.begin(), header.end(), "reasoner_calls") - header.begin();
  ASSERT_LT(calls + 4, header.size());
  EXPECT_EQ(header[calls + 4], "reasoner_tokens") << "reasoner_calls, _failures, _fallbacks, _cache_hits, _tokens together";
  int mhr_calls = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto f = SplitCsvLine(rows[i]);
    ASSERT_EQ(f.size(), header.size());
    if (f[0] == "mhr") {
      // The embedded reasoner: never failing, no tokens; asked in the episodes that needed a decision
      // (one that sees its target from the start stops before any: counted below over all rows).
      mhr_calls += std::stoi(f[calls]);
      EXPECT_EQ(f[calls + 1], "0");
      EXPECT_EQ(f[calls + 2], "0");
      EXPECT_EQ(f[calls + 3], "0");
      EXPECT_EQ(f[calls + 4], "0");
    } else {
      EXPECT_TRUE(f[calls].empty()) << rows[i];
    }
    if (f[0] == "eam" || f[0] == "mhr") {
      // The rows carry the episode's scores (run_episode_test checks their values).
      ASSERT_FALSE(f[suc].empty()) << rows[i];
      EXPECT_FALSE(f[suc + 1].empty());  // epp
    } else {
      EXPECT_TRUE(f[suc].empty()) << rows[i];
    }
  }
  EXPECT_GE(mhr_calls, 1) << "the embedded reasoner was asked in none of the mhr rows";
  const auto timing = Lines(Read("eam", "timing.csv"));
  for (size_t i = 1; i < timing.size(); ++i) {
    const auto t = SplitCsvLine(timing[i]);
    if (t[0] == "eam") {
      EXPECT_GT(std::stod(t[11]), 0.0);  // eam_s
    }
  }
  ShowOptions so;
  so.cache_dir = (dir_ / "cache").string();
  so.config = "eam";
  so.eam_step = 20;
  const std::string id = SplitCsvLine(rows[1])[3];
  std::string eam_png;
  ShowEpisode((dir_ / "eam").string(), id, so, &eam_png);
  ASSERT_FALSE(eam_png.empty());
  const cv::Mat pic = cv::imread(eam_png);
  ASSERT_FALSE(pic.empty());
  EXPECT_GT(pic.cols, 100);
  so.config = "frontier";
  try {
    ShowEpisode((dir_ / "eam").string(), id, so);
    ADD_FAILURE() << "frontier has no room map";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("room map"), std::string::npos) << e.what();
  }
}

TEST(Slurm, ArrayTasksAreShards) {
  auto env = [](std::map<std::string, std::string> vars) {
    return [vars](const char* name) -> const char* {
      auto it = vars.find(name);
      return it == vars.end() ? nullptr : it->second.c_str();
    };
  };
  EXPECT_FALSE(ShardFromSlurm(env({})).has_value());  // not in an array
  // --array=0-3: task 0 is shard 1/4; --array=1-4: task 4 is shard 4/4.
  EXPECT_EQ(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_MIN", "0"}})),
            std::make_optional(std::make_pair(1, 4)));
  EXPECT_EQ(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}})),
            std::make_optional(std::make_pair(4, 4)));
  try {
    ShardFromSlurm(env({{"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_MIN", "0"}}));
    ADD_FAILURE() << "a task outside a contiguous array";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("contiguous"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ShardFromSlurm(env({{"SLURM_ARRAY_TASK_COUNT", "four"}, {"SLURM_ARRAY_TASK_ID", "1"}})), Error);
}

}  // namespace
}  // namespace zsn::bench
