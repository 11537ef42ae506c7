// Suite files: numbers out of range, NaN, a `params` that is not a table and
// names that leave their folder are errors naming the key (they were cast
// silently, or ignored).
#include "benchmark/harness/suite.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <vector>

#include "scenes/layout/file_io.h"
#include "sim/api/error.h"

namespace zsn::bench {
namespace {

constexpr const char* kConfig = "[[config]]\nname='a'\npolicy='frontier'\n";

// ReadSuite's error for a suite of `suite_keys` under [suite] and `config`; "no error" when it reads.
std::string Message(const std::string& suite_keys, const std::string& config = kConfig) {
  const auto path = std::filesystem::temp_directory_path() / ("zsn_suite_" + std::to_string(::getpid()) + ".toml");
  scenes::WriteFileAtomic(path.string(), "[suite]\n" + suite_keys + "\n" + config);
  std::string message = "no error";
  try {
    ReadSuite(path.string());
  } catch (const FormatError& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  return message;
}

// A suite named s on data set d with one more key.
std::string KeyError(const std::string& key, const std::string& config = kConfig) {
  return Message("name='s'\ndataset='d'\n" + key, config);
}

TEST(Suite, NumbersOutOfRangeAreErrors) {
  EXPECT_EQ(KeyError(""), "no error");
  EXPECT_NE(KeyError("max_steps = 1e20").find("suite.max_steps: expected a whole number in [1, 10000000]"), std::string::npos);
  EXPECT_NE(KeyError("max_steps = 0").find("suite.max_steps: 0 is outside [1, 10000000]"), std::string::npos);
  EXPECT_NE(KeyError("max_steps = 12.5").find("suite.max_steps: expected a whole number"), std::string::npos);
  EXPECT_NE(KeyError("seed = -1").find("suite.seed: -1 is outside"), std::string::npos);
  EXPECT_NE(KeyError("limit = nan").find("suite.limit: expected a finite number"), std::string::npos);
  EXPECT_NE(KeyError("success_distance = inf").find("suite.success_distance: expected a finite number"), std::string::npos);
  EXPECT_NE(KeyError("", "[[config]]\nname='a'\npolicy='frontier'\n[config.params]\nturn_penalty=nan\n")
                .find("params.turn_penalty: expected a finite number"),
            std::string::npos);
}

TEST(Suite, SeedsAreAListOfDistinctWholeNumbers) {
  EXPECT_EQ(KeyError("seeds = [0, 1, 7]"), "no error");
  const auto path = std::filesystem::temp_directory_path() / ("zsn_seeds_" + std::to_string(::getpid()) + ".toml");
  scenes::WriteFileAtomic(path.string(), std::string("[suite]\nname='s'\ndataset='d'\nseeds = [3, 1]\n") + kConfig);
  EXPECT_EQ(ReadSuite(path.string()).seeds, (std::vector<uint64_t>{3, 1}));
  std::filesystem::remove(path);
  EXPECT_NE(KeyError("seeds = []").find("suite.seeds: expected a list of whole numbers"), std::string::npos);
  EXPECT_NE(KeyError("seeds = [1, -2]").find("suite.seeds[1]: expected a whole number >= 0"), std::string::npos);
  EXPECT_NE(KeyError("seeds = [1, 1.5]").find("suite.seeds[1]: expected a whole number >= 0"), std::string::npos);
  EXPECT_NE(KeyError("seeds = [4, 4]").find("suite.seeds: 4 is listed twice"), std::string::npos);
  EXPECT_NE(KeyError("seeds = 3").find("suite.seeds: expected a list"), std::string::npos);
}

TEST(Suite, AParamsThatIsNotATableIsAnError) {
  EXPECT_NE(KeyError("", "[[config]]\nname='a'\npolicy='frontier'\nparams=3\n").find("config[0].params: expected a table"),
            std::string::npos);
}

TEST(Suite, NamesStayInsideTheirFolders) {
  EXPECT_NE(Message("name='../../etc'\ndataset='d'").find("suite.name: '../../etc' leaves its folder"), std::string::npos);
  EXPECT_NE(Message("name='/tmp/x'\ndataset='d'").find("suite.name: '/tmp/x' is absolute"), std::string::npos);
  EXPECT_NE(Message("name='a/b'\ndataset='d'").find("holds a '/'"), std::string::npos);
  EXPECT_NE(KeyError("episodes='../other/e.jsonl.gz'").find("suite.episodes:"), std::string::npos);
}

// `configs` takes another suite's configuration table: the same rows on other episodes.
TEST(Suite, ConfigurationsFromAnotherSuite) {
  const auto dir = std::filesystem::temp_directory_path() / ("zsn_suites_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    scenes::WriteFileAtomic((dir / name).string(), text);
    return (dir / name).string();
  };
  auto error = [&](const std::string& path) -> std::string {
    try {
      ReadSuite(path);
    } catch (const FormatError& e) {
      return e.what();
    }
    return "no error";
  };
  write("base.toml", "[suite]\nname='b'\ndataset='d'\n[[config]]\nname='f'\npolicy='frontier'\n"
                     "[[config]]\nname='r'\npolicy='random'\nparams={turn_penalty=0.2}\n");
  const Suite other = ReadSuite(write("other.toml", "[suite]\nname='o'\ndataset='e'\nconfigs='base.toml'\nreference='r'\n"));
  EXPECT_EQ(other.dataset, "e");
  ASSERT_EQ(other.configs.size(), 2u);
  EXPECT_EQ(other.configs[0].name, "f");
  EXPECT_EQ(other.configs[1].policy, "random");
  EXPECT_EQ(other.configs[1].params.at("turn_penalty").number(), 0.2);
  EXPECT_EQ(other.reference, "r");
  EXPECT_NE(error(write("both.toml", "[suite]\nname='o'\ndataset='e'\nconfigs='base.toml'\n" + std::string(kConfig)))
                .find("from another file or has its own, not both"),
            std::string::npos);
  EXPECT_NE(error(write("none.toml", "[suite]\nname='o'\ndataset='e'\nconfigs='missing.toml'\n")).find("no suite file"),
            std::string::npos);
  EXPECT_NE(error(write("chain.toml", "[suite]\nname='o'\ndataset='e'\nconfigs='other.toml'\n")).find("from a third file"),
            std::string::npos);
  EXPECT_NE(error(write("self.toml", "[suite]\nname='o'\ndataset='e'\nconfigs='self.toml'\n")).find("from a third file"),
            std::string::npos);
  EXPECT_NE(error(write("ref.toml", "[suite]\nname='o'\ndataset='e'\nconfigs='base.toml'\nreference='x'\n"))
                .find("no configuration named 'x'"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

// The paper's R2V set runs every configuration of the paper suite.
TEST(Suite, ThePapersR2vSetRunsThePaperSuitesRows) {
  const Suite paper = ReadSuite("benchmark/suites/paper.toml");
  const Suite r2v = ReadSuite("benchmark/suites/paper-r2v.toml");
  EXPECT_EQ(r2v.dataset, "r2v-val");
  ASSERT_EQ(r2v.configs.size(), paper.configs.size());
  for (size_t i = 0; i < paper.configs.size(); ++i) {
    EXPECT_EQ(r2v.configs[i].name, paper.configs[i].name);
    EXPECT_EQ(r2v.configs[i].policy, paper.configs[i].policy);
    EXPECT_EQ(r2v.configs[i].params, paper.configs[i].params);
  }
  EXPECT_EQ(r2v.reference, paper.reference);
}

}  // namespace
}  // namespace zsn::bench
