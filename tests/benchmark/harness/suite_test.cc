// Suite files: numbers out of range, NaN, a `params` that is not a table and
// names that leave their folder are errors naming the key (they were cast
// silently, or ignored).
#include "benchmark/harness/suite.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <vector>

#include "scenes/layout/file_io.h"
#include "core/error.h"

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


// A suite of the text (name s, data set d); ParseSuite's error, or "no error".
std::string ParseError(const std::string& text) {
  try {
    ParseSuite("[suite]\nname='s'\ndataset='d'\n" + text, "t.toml");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "no error";
}

Suite Parsed(const std::string& text) { return ParseSuite("[suite]\nname='s'\ndataset='d'\n" + text, "t.toml"); }

// The privileged channel: an oracle is the configuration's own key, checked
// against the list; no policy parameter names one, and a policy without a
// room map cannot take the room oracles.
TEST(Suite, OraclesMakeAConfigurationPrivilegedAndNothingElseDoes) {
  const Suite s = Parsed(
      "[[config]]\nname='f'\npolicy='frontier'\n"
      "[[config]]\nname='e'\npolicy='eam-frontier'\n"
      "[[config]]\nname='o'\npolicy='eam-frontier'\noracle='rooms'\n"
      "[[config]]\nname='fd'\npolicy='frontier'\noracle='detector'\n"
      "[[config]]\nname='both'\npolicy='eam-frontier'\noracle=['rooms', 'detector']\nbounds='f'\n");
  ASSERT_EQ(s.configs.size(), 5u);
  EXPECT_FALSE(s.configs[0].privileged());
  EXPECT_FALSE(s.configs[1].privileged());
  EXPECT_EQ(s.configs[2].oracles, std::vector<std::string>{"rooms"});
  EXPECT_EQ(BoundOf(s, s.configs[2]), "e");  // the same policy and parameters, unprivileged
  EXPECT_EQ(BoundOf(s, s.configs[3]), "f");
  EXPECT_EQ(BoundOf(s, s.configs[4]), "f");  // as written
  EXPECT_EQ(BoundOf(s, s.configs[0]), "");   // an agent bounds nothing
  EXPECT_EQ(s.configs[4].oracles, (std::vector<std::string>{"detector", "rooms"}));
  // The detector oracle is the ideal detector; the others keep the suite's.
  EXPECT_TRUE(Detector(s, s.configs[3]).ideal);
  EXPECT_FALSE(Detector(s, s.configs[0]).ideal);
  EXPECT_DOUBLE_EQ(Detector(s, s.configs[0]).false_positive_rate, 0.02);

  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='eam-frontier'\noracle='room'\n").find("unknown oracle 'room'"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='eam-frontier'\nparams={oracle='rooms'}\n").find("oracle"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='eam-frontier'\nparams={rooms=1}\n").find("rooms"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='frontier'\noracle='rooms'\n").find("keeps no room map"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='eam-frontier'\noracle=['rooms', 'seen-rooms']\n")
                .find("exclude each other"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='frontier'\noracle='detector'\ndetector_recall=0.5\n")
                .find("takes no other detector settings"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='frontier'\nbounds='o'\n").find("only a privileged"), std::string::npos);
  // The suite's own detector is never the ideal one: privileged rows are configurations, marked as such.
  EXPECT_NE(Message("name='s'\ndataset='d'\ndetector='ideal'").find("privileged"), std::string::npos);
}

TEST(Suite, DetectorPresetsAndNumbersPerConfiguration) {
  const Suite s = Parsed(
      "detector_false_positives=0.1\n"
      "[[config]]\nname='a'\npolicy='frontier'\n"
      "[[config]]\nname='b'\npolicy='frontier'\ndetector='open-vocabulary'\n"
      "[[config]]\nname='c'\npolicy='frontier'\ndetector='open-vocabulary'\ndetector_confusion=0.3\nmax_steps=200\n"
      "[[config]]\nname='d'\npolicy='frontier'\ndetector='ideal'\n");
  EXPECT_DOUBLE_EQ(Detector(s, s.configs[0]).false_positive_rate, 0.1);  // the suite's
  EXPECT_DOUBLE_EQ(Detector(s, s.configs[1]).false_positive_rate, 0.15);  // the preset's
  EXPECT_DOUBLE_EQ(Detector(s, s.configs[1]).recall, 0.8);
  EXPECT_DOUBLE_EQ(Detector(s, s.configs[2]).confusion, 0.3);
  EXPECT_EQ(MaxSteps(s, s.configs[2]), 200);
  EXPECT_EQ(MaxSteps(s, s.configs[0]), 500);
  EXPECT_EQ(s.configs[3].oracles, std::vector<std::string>{"detector"});  // the ideal preset is privileged
  EXPECT_NE(ParseError("[[config]]\nname='a'\npolicy='frontier'\ndetector='perfect'\n").find("unknown detector preset"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='a'\npolicy='frontier'\ndetector_recall=1.5\n").find("probability"),
            std::string::npos);
}

TEST(Suite, ASweepExpandsIntoNamedConfigurations) {
  const Suite s = Parsed(
      "[[config]]\nname='f'\npolicy='frontier'\n"
      "[[config]]\nname='r'\npolicy='random'\n"
      "[[config]]\nname='o'\npolicy='frontier'\noracle='detector'\n"
      "[[sweep]]\nparam='detector_false_positives'\nvalues=[0.0, 0.02, 0.3]\n"
      "[[sweep]]\nparam='turn_cost'\nvalues=[0.5, 2]\nconfigs=['f']\n"
      "[[sweep]]\nparam='house_rooms'\nvalues=['2-4', '5-']\nconfigs=['f']\n");
  std::vector<std::string> names;
  for (const SuiteConfig& c : s.configs) names.push_back(c.name);
  // 0.02 is what f and r have already: those points are f and r themselves; o
  // (privileged) is not swept unless named.
  const std::vector<std::string> want = {"f", "r", "o",
                                         "f@detector_false_positives=0", "f@detector_false_positives=0.3",
                                         "r@detector_false_positives=0", "r@detector_false_positives=0.3",
                                         "f@turn_cost=0.5", "f@turn_cost=2"};
  EXPECT_EQ(names, want);
  EXPECT_DOUBLE_EQ(Detector(s, s.configs[4]).false_positive_rate, 0.3);
  EXPECT_EQ(s.configs[7].params.at("turn_cost").number(), 0.5);
  ASSERT_EQ(s.sweeps.size(), 3u);
  ASSERT_EQ(s.sweeps[0].points.size(), 6u);
  EXPECT_EQ(s.sweeps[0].points[1].config, "f");  // f at 0.02
  EXPECT_EQ(s.sweeps[0].points[1].value, "0.02");
  EXPECT_EQ(s.sweeps[0].points[5].config, "r@detector_false_positives=0.3");
  // A house filter runs nothing: its points are f's rows.
  EXPECT_TRUE(s.sweeps[2].houses);
  ASSERT_EQ(s.sweeps[2].points.size(), 2u);
  EXPECT_EQ(s.sweeps[2].points[0].config, "f");
  EXPECT_TRUE(HouseRoomsMatch("2-4", 3));
  EXPECT_FALSE(HouseRoomsMatch("2-4", 5));
  EXPECT_TRUE(HouseRoomsMatch("5-", 40));
  EXPECT_TRUE(HouseRoomsMatch("6", 6));

  EXPECT_NE(ParseError("[[config]]\nname='f'\npolicy='frontier'\n[[sweep]]\nparam='no_such'\nvalues=[1]\n")
                .find("is no parameter of policy 'frontier'"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='f'\npolicy='frontier'\n[[sweep]]\nparam='max_steps'\nvalues=[100, 100]\n")
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='f'\npolicy='frontier'\n[[sweep]]\nparam='house_rooms'\nvalues=['x']\n")
                .find("house_rooms"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='f'\npolicy='frontier'\n[[sweep]]\nparam='max_steps'\nvalues=[10]\nconfigs=['g']\n")
                .find("no configuration named 'g'"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='f'\npolicy='frontier'\n[[sweep]]\nparam='max_steps'\nvalues=[10]\nbogus=1\n")
                .find("unknown key 'bogus'"),
            std::string::npos);
  // A detector preset sweep: the ideal point is privileged.
  const Suite p = Parsed("[[config]]\nname='f'\npolicy='frontier'\n[[sweep]]\nparam='detector'\nvalues=['default', 'ideal']\n");
  ASSERT_EQ(p.configs.size(), 2u);
  EXPECT_EQ(p.configs[1].name, "f@detector=ideal");
  EXPECT_TRUE(p.configs[1].privileged());
  EXPECT_EQ(p.sweeps[0].points[0].config, "f");
}


// A value is the configuration's own by the settings in force (the suite's
// detector preset too), a swept upper bound bounds the same point of its
// agent, and a suite taking another's configurations expands that file's
// sweeps against its own settings.
TEST(Suite, SweepPointsFollowTheSettingsInForce) {
  const Suite s = Parsed(
      "detector='open-vocabulary'\nmax_steps=300\n"
      "[[config]]\nname='f'\npolicy='frontier'\n"
      "[[config]]\nname='o'\npolicy='frontier'\noracle='detector'\n"
      "[[sweep]]\nparam='detector'\nvalues=['default', 'open-vocabulary']\nconfigs=['f']\n"
      "[[sweep]]\nparam='max_steps'\nvalues=[300, 100]\nconfigs=['f', 'o']\n");
  ASSERT_EQ(s.sweeps[0].points.size(), 2u);
  EXPECT_EQ(s.sweeps[0].points[0].config, "f@detector=default");
  EXPECT_EQ(s.sweeps[0].points[1].config, "f");  // the suite's preset is f's
  const auto find = [&](const std::string& name) {
    for (const SuiteConfig& c : s.configs) {
      if (c.name == name) return c;
    }
    ADD_FAILURE() << name;
    return SuiteConfig();
  };
  EXPECT_DOUBLE_EQ(Detector(s, find("f@detector=default")).false_positive_rate, 0.02);
  EXPECT_EQ(BoundOf(s, find("o")), "f");
  EXPECT_EQ(BoundOf(s, find("o@max_steps=100")), "f@max_steps=100");
  EXPECT_EQ(MaxSteps(s, find("o@max_steps=100")), 100);
  EXPECT_EQ(find("f@max_steps=100").swept_from, "f");
  EXPECT_NE(ParseError("[[config]]\nname='o'\npolicy='frontier'\noracle='detector'\n"
                       "[[sweep]]\nparam='detector_recall'\nvalues=[1]\nconfigs=['o']\n")
                .find("cannot be swept"),
            std::string::npos);
  EXPECT_NE(ParseError("[[config]]\nname='a'\npolicy='frontier'\noracle='detector'\n"
                       "[[config]]\nname='b'\npolicy='frontier'\noracle='detector'\nbounds='a'\n")
                .find("is privileged"),
            std::string::npos);
  // An upper bound with another budget than its agent's is not paired with it.
  const Suite budget = Parsed("[[config]]\nname='f'\npolicy='frontier'\n"
                              "[[config]]\nname='o'\npolicy='frontier'\noracle='detector'\nmax_steps=100\n");
  EXPECT_EQ(BoundOf(budget, budget.configs[1]), "");

  const auto dir = std::filesystem::temp_directory_path() / ("zsn_sweeps_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  scenes::WriteFileAtomic((dir / "base.toml").string(),
                          "[suite]\nname='b'\ndataset='d'\nmax_steps=500\n[[config]]\nname='f'\npolicy='frontier'\n"
                          "[[sweep]]\nparam='max_steps'\nvalues=[300, 500]\n");
  scenes::WriteFileAtomic((dir / "other.toml").string(),
                          "[suite]\nname='o'\ndataset='e'\nmax_steps=300\nconfigs='base.toml'\n");
  const Suite other = ReadSuite((dir / "other.toml").string());
  std::vector<std::string> names;
  for (const SuiteConfig& c : other.configs) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"f", "f@max_steps=500"}));  // 300 is f's here
  ASSERT_EQ(other.sweeps.size(), 1u);
  EXPECT_EQ(other.sweeps[0].points[0].config, "f");
  EXPECT_EQ(MaxSteps(other, other.configs[1]), 500);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace zsn::bench
