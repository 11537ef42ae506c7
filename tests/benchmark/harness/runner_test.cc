#include "benchmark/harness/runner.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "benchmark/harness/suite.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "sim/api/error.h"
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
    scenes::Recipe r;
    r.name = "tiny";
    r.source = "procgen";
    r.seed = 2;
    r.count = 2;
    r.models = false;  // boxes: fast
    scenes::BuildOptions o;
    o.cache_dir = (dir_ / "cache").string();
    scenes::BuildDataset(r, o);
    std::vector<sim::Episode> all;
    for (const char* name : {"tiny-0", "tiny-1"}) {
      const auto scene = sim::SceneModel::Load((dir_ / "cache" / "tiny" / (std::string(name) + ".scene.json")).string());
      sim::EpisodeSpec spec;
      spec.per_scene = 2;
      spec.seed = 3;
      auto eps = sim::MakeEpisodes(*scene, std::string(name) + ".scene.json", spec);
      all.insert(all.end(), eps.begin(), eps.end());
    }
    sim::WriteEpisodes((dir_ / "cache" / "tiny" / "episodes.jsonl.gz").string(), all);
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
  EXPECT_NE(error("[suite]\nname='x'\ndataset='tiny'\n[[config]]\nname='a'\npolicy='teleport'\n").find("unknown policy 'teleport'"),
            std::string::npos);
  EXPECT_NE(error("[suite]\nname='x'\ndataset='tiny'\n[[config]]\nname='a'\npolicy='frontier'\n[config.params]\nwarp=1\n")
                .find("has no parameter 'warp'"), std::string::npos);
  EXPECT_NE(error("[suite]\nname='x'\ndataset='nowhere'\n[[config]]\nname='a'\npolicy='frontier'\n").find("no data set 'nowhere'"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "episodes.csv"));
}

}  // namespace
}  // namespace zsn::bench
