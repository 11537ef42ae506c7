#include <fmt/format.h>

#include "benchmark/cli/bench_commands.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <tuple>
#include <string>
#include <vector>

#include "agent/eam/room_classifiers.h"
#include "agent/policies/policy.h"
#include "agent/reasoning/registry.h"
#include "benchmark/harness/mpi_runner.h"
#include "benchmark/harness/controls.h"
#include "benchmark/harness/paired.h"
#include "benchmark/harness/plots.h"
#include "benchmark/harness/report.h"
#include "benchmark/harness/results.h"
#include "benchmark/harness/runner.h"
#include "benchmark/harness/show.h"
#include "benchmark/harness/suite.h"
#include "benchmark/harness/tables.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"
#include "core/shipped.h"

#include <nlohmann/json.hpp>

namespace zsn::cli {
namespace {

namespace fs = std::filesystem;

// The summary's "all" rows as a table, and the plots.
void Report(const std::string& dir) {
  const std::string summary = (fs::path(dir) / "summary.csv").string();
  std::printf("\n%s\n", bench::SummaryTable(scenes::ReadFile(summary), summary).c_str());
  if (fs::exists(fs::path(dir) / "paired.csv")) {
    std::printf("paired differences against the reference: %s\n", (fs::path(dir) / "paired.csv").string().c_str());
  }
  const bench::PlotReport plots = bench::WritePlots(dir);
  if (!plots.note.empty()) std::printf("%s\n", plots.note.c_str());
  for (const std::string& f : plots.files) std::printf("plot: %s\n", f.c_str());
}

struct RunArgs {
  std::string suite, shard;
  bool mpi = false;
  bench::RunOptions options;
};

struct MergeArgs {
  std::string suite, out;
  std::vector<std::string> dirs;
};

struct ShowArgs {
  std::string results, episode;
  bench::ShowOptions options;
};

struct ReportArgs {
  std::string results;
  bench::ReportOptions options;
};

// `zsonbench run`.
void AddRunCommand(CLI::App& app) {
  auto ra = std::make_shared<RunArgs>();
  auto* rs = app.add_subcommand("run", "run a benchmark suite (TOML): every configuration on every episode");
  rs->add_option("SUITE", ra->suite, "a suite file (benchmark/suites/*.toml)")->required();
  rs->add_option("-j,--workers", ra->options.workers, "worker threads")->capture_default_str();
  rs->add_option("--out", ra->options.out_dir, "results folder (default results/<suite name>)");
  rs->add_option("--cache", ra->options.cache_dir, "where data sets live (default $ZSN_CACHE or .cache/zsonbench)");
  rs->add_option("--shard", ra->shard,
                 "K/N: run only the K-th of N shares of the rows (then zsonbench merge); in a Slurm job array it "
                 "defaults to the array task's");
  rs->add_flag("!--no-progress", ra->options.progress, "no progress line");
  rs->add_flag("--force", ra->options.force,
               "rows of a configuration whose settings (flags, defaults, seed, limits, data set, episodes) changed "
               "since they were made are dropped and run again (without it the run stops, naming what changed)");
  rs->add_flag("--mpi", ra->mpi,
               "run on MPI ranks (mpirun -np N zsonbench run SUITE --mpi): rank 0 hands out rows to ranks 1..N-1 and "
               "writes the files");
  rs->callback([ra] {
    std::unique_ptr<bench::MpiSession> mpi;
    if (ra->mpi) mpi = std::make_unique<bench::MpiSession>();
    const bench::Suite suite = bench::ReadSuite(api::ShippedPath(ra->suite));
    bench::RunOptions o = ra->options;
    if (!ra->shard.empty()) {
      std::tie(o.shard_index, o.shard_count) = bench::ParseShard(ra->shard);
    } else if (const auto slurm = bench::ShardFromSlurm([](const char* name) { return std::getenv(name); })) {
      std::tie(o.shard_index, o.shard_count) = *slurm;  // a task of a Slurm job array
      if (!mpi || mpi->rank() == 0) std::fprintf(stderr, "Slurm array task: shard %d/%d\n", o.shard_index, o.shard_count);
    }
    if (mpi && mpi->rank() > 0) {  // a worker rank: rank 0 reports
      bench::RunSuiteMpi(suite, o, *mpi);
      return;
    }
    const bench::RunReport r = mpi ? bench::RunSuiteMpi(suite, o, *mpi) : bench::RunSuite(suite, o);
    if (r.dropped) std::printf("%s: dropped %d rows made under other settings (--force)\n", r.out_dir.c_str(), r.dropped);
    std::printf("%s: %d rows (%d run now, %d resumed, %d failed%s); episodes.csv, summary.csv, timing.csv, "
                "trajectories.jsonl, run.json\n",
                r.out_dir.c_str(), r.rows, r.ran, r.resumed, r.failures,
                r.missing ? (", " + std::to_string(r.missing) + " in other shards").c_str() : "");
    Report(r.out_dir);
  });
}

// `zsonbench compare`.
void AddCompareCommand(CLI::App& app) {
  auto ca = std::make_shared<std::vector<std::string>>();
  auto want = std::make_shared<std::pair<double, double>>(0.0, 0.0);  // SR, SPL points to detect
  auto* cp = app.add_subcommand("compare", "paired differences of two configurations of a results folder (A - B)");
  cp->add_option("RESULTS", *ca, "RESULTS A B: the folder and two configuration names")->required()->expected(3);
  cp->add_option("--detect-sr", want->first,
                 "also say how many houses a set needs to detect an SR difference of this many points (80% power, 5% "
                 "level), from this set's variance and clustering")
      ->check(CLI::PositiveNumber);
  cp->add_option("--detect-spl", want->second, "the same for an SPL difference")->check(CLI::PositiveNumber);
  cp->callback([ca, want] {
    const std::string& dir = (*ca)[0];
    const std::string path = (fs::path(dir) / "episodes.csv").string();
    const auto scores = bench::ReadScores(scenes::ReadFile(path), path);
    for (size_t k : {1u, 2u}) {
      if (!scores.count((*ca)[k])) {
        std::string names;
        for (const auto& [name, s] : scores) names += (names.empty() ? "" : ", ") + name;
        throw Error(path + ": no configuration '" + (*ca)[k] + "' (there: " + names + ")");
      }
    }
    // The bootstrap seed paired.csv used: the suite's seed + 11.
    uint64_t seed = 11;
    const std::string run = (fs::path(dir) / "run.json").string();
    if (fs::exists(run)) seed += nlohmann::json::parse(scenes::ReadFile(run)).at("suite").value("seed", uint64_t{0});
    const bench::PairedComparison c =
        bench::ComparePaired((*ca)[1], scores.at((*ca)[1]), (*ca)[2], scores.at((*ca)[2]), seed);
    std::printf("%s", bench::FormatComparison(c).c_str());
    // Within groups of episodes (benchmark/harness/controls.h).
    const std::string breakdown =
        bench::FormatBreakdown(bench::Breakdown(bench::ReadCsvTable(path), (*ca)[1], (*ca)[2], seed));
    if (!breakdown.empty()) std::printf("where the difference lies (paired, 95%% bootstrap over each group's houses):\n%s", breakdown.c_str());
    for (const auto& [points, power, name] : {std::make_tuple(want->first, &c.sr_power, "SR"),
                                              std::make_tuple(want->second, &c.spl_power, "SPL")}) {
      if (points <= 0.0) continue;
      std::printf("  to detect %.1f %s pts (measured: variance %.4f, ICC %.3f over %d houses of %.1f episodes):", points, name,
                  power->variance, power->icc, power->clusters, power->clusters ? double(power->n) / power->clusters : 0.0);
      for (int m : {1, 2, 3, 5}) {
        const double k = bench::HousesNeeded(*power, points / 100.0, m);
        std::printf(" %d a house: %.0f houses (%.0f episodes);", m, k, k * m);
      }
      std::printf("\n");
    }
  });
}

// `zsonbench merge`.
void AddMergeCommand(CLI::App& app) {
  auto ma = std::make_shared<MergeArgs>();
  auto* mg = app.add_subcommand("merge", "merge the result folders of zsonbench run --shard K/N into one");
  mg->add_option("SUITE", ma->suite, "the suite file the shards ran")->required();
  mg->add_option("SHARDS", ma->dirs, "the shard result folders")->required();
  mg->add_option("--out", ma->out, "merged folder (default results/<suite name>)");
  mg->callback([ma] {
    const bench::Suite suite = bench::ReadSuite(api::ShippedPath(ma->suite));
    const std::string out = ma->out.empty() ? (fs::path("results") / suite.name).string() : ma->out;
    const bench::MergeReport r = bench::MergeResults(suite, ma->dirs, out);
    std::printf("%s: %d rows from %d shards (%d failed)\n", r.out_dir.c_str(), r.written.rows, r.shards,
                r.written.failures);
    if (r.written.missing > 0) {
      std::printf("warning: %d rows of the suite are in none of the shards; zsonbench run %s --out %s runs them\n",
                  r.written.missing, ma->suite.c_str(), out.c_str());
    }
    Report(r.out_dir);
  });
}

// `zsonbench plot`.
void AddPlotCommand(CLI::App& app) {
  auto plot_dir = std::make_shared<std::string>();
  auto* pl = app.add_subcommand("plot", "redraw the plots of a results folder (gnuplot, PNG and SVG)");
  pl->add_option("RESULTS", *plot_dir, "a results folder")->required();
  pl->callback([plot_dir] {
    const bench::PlotReport plots = bench::WritePlots(*plot_dir);
    if (!plots.note.empty()) std::printf("%s\n", plots.note.c_str());
    for (const std::string& f : plots.files) std::printf("plot: %s\n", f.c_str());
  });
}

// `zsonbench show`.
void AddShowCommand(CLI::App& app) {
  auto sa = std::make_shared<ShowArgs>();
  auto* sh = app.add_subcommand("show", "draw one episode's trajectory on the house's top-down picture");
  sh->add_option("RESULTS", sa->results, "a results folder")->required();
  sh->add_option("EPISODE", sa->episode, "an episode id (episodes.csv, episode_id)")->required();
  sh->add_option("--config", sa->options.config, "the configuration, when the folder has several");
  sh->add_option("--out", sa->options.out, "PNG path (default RESULTS/show/<config>__<episode>.png)");
  sh->add_option("--cache", sa->options.cache_dir, "where data sets live (default $ZSN_CACHE or .cache/zsonbench)");
  sh->add_option("--eam", sa->options.eam_step, "also draw the EAM's room map at this step (replays the episode)");
  sh->add_flag("--video", sa->options.video,
               "also write an MP4: the first-person view beside the top-down map with the path so far");
  sh->add_option("--fps", sa->options.fps, "the video's steps a second")->capture_default_str();
  sh->callback([sa] {
    std::string eam, video;
    std::printf("%s\n", bench::ShowEpisode(sa->results, sa->episode, sa->options, &eam, &video).c_str());
    if (!eam.empty()) std::printf("%s\n", eam.c_str());
    if (!video.empty()) std::printf("%s\n", video.c_str());
  });
}

// `zsonbench report`.
void AddReportCommand(CLI::App& app) {
  auto rep = std::make_shared<ReportArgs>();
  auto* rp = app.add_subcommand("report", "write the report of a results folder: report.md (and with --html, report.html)");
  rp->add_option("RESULTS", rep->results, "a results folder")->required();
  rp->add_flag("--html", rep->options.html,
               "also write report.html: one self-contained page with the tables, the plots and a sortable table of the "
               "episodes with their trajectory pictures");
  rp->add_option("--cache", rep->options.cache_dir, "where data sets live (default $ZSN_CACHE or .cache/zsonbench)");
  rp->add_option("--pictures", rep->options.max_pictures, "at most this many episode pictures in the page")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  rp->callback([rep] {
    const bench::ReportFiles f = bench::WriteReport(rep->results, rep->options);
    std::printf("report: %s\n", f.markdown.c_str());
    if (!f.html.empty()) std::printf("page: %s (%d episode pictures)\n", f.html.c_str(), f.embedded_pictures);
    if (!f.note.empty()) std::printf("note: %s\n", f.note.c_str());
  });
}

// `zsonbench policies`.
void AddPoliciesCommand(CLI::App& app) {
  auto* pol = app.add_subcommand("policies",
                                  "list the policies and their parameters with defaults, then the reasoner backends "
                                  "and room classifiers they take by name");
  pol->callback([] {
    for (const agent::PolicyEntry* e : agent::PolicyRegistry::Default().entries()) {
      std::printf("%s: %s\n", e->name.c_str(), e->summary.c_str());
      for (const agent::ParamSpec& p : e->params) {
        const std::string d = p.default_value.is_text() ? "\"" + p.default_value.text() + "\""
                                                        : fmt::format("{:g}", p.default_value.number());
        std::printf("  --param %s=%s    %s\n", p.name.c_str(), d.c_str(), p.help.c_str());
      }
    }
    std::printf("\nreasoner backends (--param reasoner=NAME):\n");
    for (const auto* b : agent::reasoning::Backends().entries()) std::printf("  %s: %s\n", b->name.c_str(), b->summary.c_str());
    std::printf("\nroom classifiers (--param room_classifier=NAME):\n");
    for (const auto* c : agent::eam::RoomClassifiers().entries()) std::printf("  %s: %s\n", c->name.c_str(), c->summary.c_str());
  });
}

}  // namespace

void AddBenchCommands(CLI::App& app) {
  AddRunCommand(app);
  AddCompareCommand(app);
  AddMergeCommand(app);
  AddPlotCommand(app);
  AddShowCommand(app);
  AddReportCommand(app);
  AddPoliciesCommand(app);
}

}  // namespace zsn::cli
