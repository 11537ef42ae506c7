#include "benchmark/harness/report.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "benchmark/harness/results.h"
#include "benchmark/harness/runner.h"
#include "benchmark/harness/suite.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "tests/benchmark/harness/tiny_dataset.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

// Two configurations on the tiny data set, run once for every test.
class ReportTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("zsn_report_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    testdata::MakeTinyDataset(dir_ / "cache");
    scenes::WriteFileAtomic((dir_ / "suite.toml").string(), R"([suite]
name = "tiny-report"
dataset = "tiny"
seed = 4
max_steps = 40
reference = "frontier"

[[config]]
name = "frontier"
policy = "frontier"

[[config]]
name = "random <b>"
policy = "random"

[[config]]
name = "frontier-ideal"
policy = "frontier"
oracle = "detector"

[[sweep]]
param = "max_steps"
values = [20, 40]
configs = ["frontier"]
)");
    RunOptions o;
    o.workers = 2;
    o.out_dir = (dir_ / "results").string();
    o.cache_dir = (dir_ / "cache").string();
    RunSuite(ReadSuite((dir_ / "suite.toml").string()), o);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Results() { return (dir_ / "results").string(); }
  static ReportOptions Options(bool html) {
    ReportOptions o;
    o.html = html;
    o.cache_dir = (dir_ / "cache").string();
    return o;
  }
  static fs::path dir_;
};
fs::path ReportTest::dir_;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST_F(ReportTest, TheMarkdownHasEveryTableAndAPicturePerConfiguration) {
  const ReportFiles f = WriteReport(Results(), Options(false));
  EXPECT_TRUE(f.html.empty());
  const std::string md = scenes::ReadFile(f.markdown);
  for (const char* section : {"## Summary", "## Paired differences", "## Worst cases", "## Why episodes failed",
                              "## After the target is seen", "## Per target category", "## Plots",
                              "## Trajectories on episode"}) {
    EXPECT_NE(md.find(section), std::string::npos) << section;
  }
  // The taxonomy's rows: one per configuration, its failed count as episodes.csv has it.
  const CsvTable rows = ReadCsvTable((dir_ / "results" / "episodes.csv").string());
  int failed_frontier = 0;
  for (const auto& r : rows.rows) failed_frontier += r[rows.Need("config")] == "frontier" && r[rows.Need("success")] == "0";
  EXPECT_NE(md.find("| frontier | 4 | " + std::to_string(failed_frontier) + " |"), std::string::npos) << md;
  // The summary's rows with their intervals, as summary.csv has them.
  EXPECT_NE(md.find("| frontier | 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| random <b> | 4 |"), std::string::npos);
  EXPECT_GE(Count(md, " ["), 8);
  // One picture per configuration on the first episode, a real PNG of the house.
  ASSERT_EQ(f.pictures.size(), 4u);  // frontier, random <b>, frontier-ideal, frontier@max_steps=20
  for (const std::string& p : f.pictures) {
    const cv::Mat img = cv::imread(p);
    ASSERT_FALSE(img.empty()) << p;
    EXPECT_GT(img.cols, 200);
    EXPECT_NE(md.find(fs::relative(p, Results()).string()), std::string::npos);
  }
  EXPECT_TRUE(f.note.empty()) << f.note;
}

// The positive controls: the privileged row is marked and set beside the
// configuration it bounds, the sweep's point at 40 steps is frontier itself
// and the one at 20 its own configuration, and the breakdown has its groups.
TEST_F(ReportTest, UpperBoundsSweepsAndTheBreakdown) {
  const ReportFiles f = WriteReport(Results(), Options(true));
  const std::string md = scenes::ReadFile(f.markdown);
  for (const char* section : {"## Upper bounds (privileged)", "## Sweeps", "## Where the difference lies",
                              "### frontier-ideal minus frontier", "frontier-ideal [privileged: detector]"}) {
    EXPECT_NE(md.find(section), std::string::npos) << section;
  }
  EXPECT_NE(md.find("| frontier-ideal | detector | frontier | 4 |"), std::string::npos) << md;
  EXPECT_NE(scenes::ReadFile(f.html).find("Upper bounds (privileged)"), std::string::npos);
  const CsvTable rows = ReadCsvTable((dir_ / "results" / "episodes.csv").string());
  int ideal = 0, short_budget = 0;
  for (const auto& r : rows.rows) {
    const std::string& c = r[rows.Need("config")];
    EXPECT_EQ(r[rows.Need("privileged")], c == "frontier-ideal" ? "detector" : "") << c;
    ideal += c == "frontier-ideal";
    if (c == "frontier@max_steps=20") {
      ++short_budget;
      EXPECT_EQ(r[rows.Need("max_steps")], "20");
      EXPECT_LE(std::stoi(r[rows.Need("steps")]), 20);
    }
    EXPECT_GE(std::stoi(r[rows.Need("house_rooms")]), 1);
  }
  EXPECT_EQ(ideal, 4);
  EXPECT_EQ(short_budget, 4);
  const CsvTable sweeps = ReadCsvTable((dir_ / "results" / "sweeps.csv").string());
  ASSERT_EQ(sweeps.rows.size(), 2u);
  EXPECT_EQ(sweeps.rows[0][sweeps.Need("config")], "frontier@max_steps=20");
  EXPECT_EQ(sweeps.rows[1][sweeps.Need("config")], "frontier");
  EXPECT_TRUE(fs::exists(dir_ / "results" / "plots" / "sweep_max_steps.svg"));
  const CsvTable bounds = ReadCsvTable((dir_ / "results" / "upper_bounds.csv").string());
  ASSERT_EQ(bounds.rows.size(), 1u);
  EXPECT_EQ(bounds.rows[0][bounds.Need("bounds")], "frontier");
  EXPECT_TRUE(fs::exists(dir_ / "results" / "breakdown.csv"));
}

TEST_F(ReportTest, WithoutTheHousesItSaysSoAndHasNoPictures) {
  ReportOptions o = Options(true);
  o.cache_dir = (dir_ / "elsewhere").string();
  const fs::path copy = dir_ / "copy";
  fs::remove_all(copy);
  fs::create_directories(copy);
  for (const char* name : {"run.json", "summary.csv", "episodes.csv", "paired.csv", "timing.csv", "trajectories.jsonl"}) {
    fs::copy_file(dir_ / "results" / name, copy / name);
  }
  const ReportFiles f = WriteReport(copy.string(), o);
  EXPECT_TRUE(f.pictures.empty());
  EXPECT_EQ(f.embedded_pictures, 0);
  EXPECT_NE(f.note.find("scene files are not here"), std::string::npos) << f.note;
  EXPECT_NE(scenes::ReadFile(f.markdown).find("scene files are not here"), std::string::npos);
}

TEST_F(ReportTest, BadFoldersAreNamedErrors) {
  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  EXPECT_THROW(WriteReport(empty.string(), Options(false)), Error);
  const fs::path cut = dir_ / "cut";
  fs::remove_all(cut);
  fs::create_directories(cut);
  for (const char* name : {"run.json", "summary.csv", "episodes.csv"}) fs::copy_file(dir_ / "results" / name, cut / name);
  scenes::WriteFileAtomic((cut / "summary.csv").string(), "config,target,n\nfrontier,all\n");
  try {
    WriteReport(cut.string(), Options(false));
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.csv"), std::string::npos) << e.what();
  }
}

// The paper's rows beside ours by configuration name, and a sentence per
// ordering: here a made-up table and two orderings of the two rows, one of
// which must hold and the other not (they are opposites), unless the means tie.
TEST_F(ReportTest, ThePapersRowsStandBesideOursWithAVerdictPerOrdering) {
  const fs::path tables = dir_ / "tables.json";
  scenes::WriteFileAtomic(tables.string(), R"({"tables": [{"title": "Table 9: made up", "metrics": ["sr", "spl"],
    "datasets": ["HM3D"], "rows": [{"label": "Frontier", "config": "frontier", "HM3D": {"sr": 33.7, "spl": 15.3}},
                                   {"label": "Random", "config": "random <b>", "HM3D": {"sr": 30.0, "spl": 12.0}},
                                   {"label": "Absent", "config": "absent", "HM3D": {"sr": 1.0, "spl": 1.0}}]}],
    "orderings": [{"claim": "frontier > random", "metric": "soft_spl", "configs": ["frontier", "random <b>"]},
                  {"claim": "random > frontier", "metric": "soft_spl", "configs": ["random <b>", "frontier"]},
                  {"claim": "absent > frontier", "metric": "spl", "configs": ["absent", "frontier"]}]})");
  ReportOptions o = Options(false);
  o.paper_tables = tables.string();
  const std::string md = scenes::ReadFile(WriteReport(Results(), o).markdown);
  EXPECT_NE(md.find("### Table 9: made up"), std::string::npos) << md;
  EXPECT_NE(md.find("| Frontier | frontier |"), std::string::npos);
  EXPECT_NE(md.find("| 33.7 |"), std::string::npos);
  EXPECT_NE(md.find("| Absent | absent | (not run) |"), std::string::npos);
  const size_t a = md.find("- frontier > random (soft_spl): "), b = md.find("- random > frontier (soft_spl): ");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const bool first = md.compare(a + 32, 4, "repr") == 0, second = md.compare(b + 32, 4, "repr") == 0;
  EXPECT_NE(first, second) << md.substr(a, 400);
  EXPECT_NE(md.find("paired frontier - random <b>"), std::string::npos);
  EXPECT_EQ(md.find("absent > frontier"), std::string::npos);  // an ordering with a row not run is left out
  // A broken tables file is a named error.
  scenes::WriteFileAtomic(tables.string(), R"({"tables": [{"title": 3}]})");
  EXPECT_THROW(WriteReport(Results(), o), FormatError);
}

// The page in a real browser (Debian's chromium, headless): it loads without a
// console message or script error, its script ran (data-ready), its tables,
// plots and pictures are in the DOM, and what came from the rows is escaped.
TEST_F(ReportTest, ThePageLoadsInChromiumWithoutErrors) {
  const ReportFiles f = WriteReport(Results(), Options(true));
  ASSERT_FALSE(f.html.empty());
  EXPECT_EQ(f.embedded_pictures, 16);  // 4 configurations x 4 episodes
  const std::string page = scenes::ReadFile(f.html);
  EXPECT_EQ(page.find("<b>"), std::string::npos);  // the configuration's name is text, not markup
  EXPECT_NE(page.find("random &lt;b&gt;"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // self-contained
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);

  const char* chromium = std::getenv("ZSN_CHROMIUM");
  const std::string browser = chromium ? chromium : "/usr/bin/chromium";
  if (!fs::exists(browser)) GTEST_SKIP() << browser << " is not installed (.ci/install installs Debian's chromium)";
  const fs::path profile = dir_ / "chromium-profile", dom = dir_ / "dom.html", log = dir_ / "chromium.log";
  const std::string command = "'" + browser +
                              "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                              "--disable-background-networking --disable-component-update --disable-sync "
                              "--user-data-dir='" + profile.string() + "' --enable-logging=stderr --v=0 --dump-dom 'file://" +
                              fs::absolute(f.html).string() + "' > '" + dom.string() + "' 2> '" + log.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << scenes::ReadFile(log.string());
  const std::string out = scenes::ReadFile(dom.string());
  const std::string messages = scenes::ReadFile(log.string());
  EXPECT_EQ(messages.find("CONSOLE"), std::string::npos) << messages;
  // The attributes the page's scripts set: on <body> when the script ran,
  // on <html> for each script error.
  const size_t html = out.find("<html"), body = out.find("<body");
  ASSERT_NE(html, std::string::npos);
  ASSERT_NE(body, std::string::npos);
  const std::string html_tag = out.substr(html, out.find('>', html) - html);
  const std::string body_tag = out.substr(body, out.find('>', body) - body);
  EXPECT_NE(body_tag.find("data-ready=\"1\""), std::string::npos) << body_tag;
  EXPECT_EQ(html_tag.find("data-errors"), std::string::npos) << html_tag;
  for (const char* id : {"id=\"summary\"", "id=\"paired\"", "id=\"worst\"", "id=\"categories\"", "id=\"episodes\""}) {
    EXPECT_NE(out.find(id), std::string::npos) << id;
  }
  EXPECT_EQ(Count(out, "<svg"), 3);  // sr_spl, spl_d0 and the sweep's
  EXPECT_EQ(Count(out, "class=\"traj\""), 16);
}

}  // namespace
}  // namespace zsn::bench
