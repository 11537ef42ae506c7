#include "benchmark/harness/tables.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "benchmark/harness/results.h"
#include "core/error.h"

namespace zsn::bench {
namespace {

TEST(Tables, SummaryTableShowsTheAllRowsAligned) {
  const std::string csv =
      "config,target,n,sr,sr_lo,sr_hi,spl,spl_lo,spl_hi,soft_spl,soft_spl_lo,soft_spl_hi,dtg,dtg_lo,dtg_hi,other\n"
      "frontier,all,141,0.581560,0.503546,0.659574,0.301383,0.254411,0.348439,0.357141,0.317145,0.397977,4.280248,"
      "3.340408,5.206590,9\n"
      "frontier,bed,26,1,1,1,1,1,1,1,1,1,0,0,0,9\n"
      "eam-mhr,all,141,0.56,0.475,0.638,0.272,0.2,0.3,0.3,0.25,0.35,12.5,10,15,9\n";
  EXPECT_EQ(SummaryTable(csv, "summary.csv"),
            "configuration     n                SR %               SPL %           SoftSPL %                  DTG m\n"
            "frontier        141   58.2 [50.4, 66.0]   30.1 [25.4, 34.8]   35.7 [31.7, 39.8]      4.28 [3.34, 5.21]\n"
            "eam-mhr         141   56.0 [47.5, 63.8]   27.2 [20.0, 30.0]   30.0 [25.0, 35.0]   12.50 [10.00, 15.00]\n");
  try {
    SummaryTable("config,target,n\n", "old.csv");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("old.csv: no column 'sr'"), std::string::npos) << e.what();
  }
}

// SUC and EPP of the policies that keep a room map, "-" for the others.
TEST(Tables, TheRoomMapsScoresBesideTheEamPolicies) {
  const std::string csv =
      "config,target,n,sr,sr_lo,sr_hi,spl,spl_lo,spl_hi,soft_spl,soft_spl_lo,soft_spl_hi,dtg,dtg_lo,dtg_hi,suc,epp\n"
      "frontier,all,2,0.5,0,1,0.2,0,0.4,0.2,0,0.4,1,0,2,,\n"
      "eam-mhr,all,2,1,1,1,0.5,0.4,0.6,0.5,0.4,0.6,0,0,0,0.541683,0.058742\n";
  const std::string t = SummaryTable(csv, "summary.csv");
  const std::vector<std::string> lines = [&] {
    std::vector<std::string> out;
    std::istringstream in(t);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }();
  ASSERT_EQ(lines.size(), 3u) << t;
  EXPECT_NE(lines[0].find("SUC %   EPP %"), std::string::npos) << t;
  EXPECT_EQ(lines[1].substr(lines[1].size() - 13), "    -       -") << t;
  EXPECT_EQ(lines[2].substr(lines[2].size() - 13), " 54.2     5.9") << t;
  // Without a configuration that keeps a room map, no such columns.
  EXPECT_EQ(SummaryTable("config,target,n,sr,sr_lo,sr_hi,spl,spl_lo,spl_hi,soft_spl,soft_spl_lo,soft_spl_hi,dtg,dtg_lo,"
                         "dtg_hi,suc,epp\nfrontier,all,2,0.5,0,1,0.2,0,0.4,0.2,0,0.4,1,0,2,,\n",
                         "summary.csv")
                .find("SUC"),
            std::string::npos);
}

// An upper bound is marked beside its name (benchmark/harness/oracles.h).
TEST(Tables, APrivilegedRowIsMarked) {
  const std::string csv =
      "config,target,n,sr,sr_lo,sr_hi,spl,spl_lo,spl_hi,soft_spl,soft_spl_lo,soft_spl_hi,dtg,dtg_lo,dtg_hi,privileged\n"
      "eam-mhr,all,2,0.5,0,1,0.2,0,0.4,0.2,0,0.4,1,0,2,\n"
      "oracle-rooms,all,2,1,1,1,0.5,0.4,0.6,0.5,0.4,0.6,0,0,0,rooms\n";
  const std::string t = SummaryTable(csv, "summary.csv");
  EXPECT_NE(t.find("oracle-rooms [privileged: rooms]"), std::string::npos) << t;
  EXPECT_EQ(t.find("eam-mhr [privileged"), std::string::npos) << t;
}

// The one reader of a results folder's CSV files (report, plots, tables).
TEST(Tables, ACsvTableFindsColumnsByNameAndChecksEveryRowsWidth) {
  const CsvTable t = ParseCsvTable("config,d0,spl\nfrontier,15.5,0.3\n\n\"a,b\",16,0\n", "e.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.Column("spl"), 2);
  EXPECT_EQ(t.Column("sr"), -1);
  EXPECT_EQ(t.rows[1][t.Need("config")], "a,b");
  auto error = [](const std::string& text) -> std::string {
    try {
      const CsvTable x = ParseCsvTable(text, "e.csv");
      x.Need("sr");
    } catch (const FormatError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("config,sr\nfrontier,1\nrandom\n").find("e.csv:3: 1 fields where the header has 2"), std::string::npos);
  EXPECT_NE(error("").find("e.csv: empty (no header)"), std::string::npos);
  EXPECT_NE(error("config,spl\n").find("e.csv: no column 'sr'"), std::string::npos);
  EXPECT_EQ(error("config,sr\nfrontier,1\n"), "no error");
}

}  // namespace
}  // namespace zsn::bench
