// The zsonbench command: one binary, a subcommand per job.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "benchmark/cli/bench_commands.h"
#include "benchmark/harness/build_info.h"
#include "benchmark/cli/diffusion_commands.h"
#include "benchmark/cli/eam_commands.h"
#include "benchmark/cli/reasoning_commands.h"
#include "benchmark/cli/sbert_commands.h"
#include "benchmark/cli/scenes_commands.h"
#include "benchmark/cli/sim_commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  // glibc trimming makes large per-frame allocations slow (DESIGN.md).
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 256 << 20);

  CLI::App app{"zsonbench: a benchmark harness for zero-shot object navigation in simulated houses"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("zsonbench ") + ZSN_VERSION + " (" + zsn::bench::GitRevision() + ")");
  zsn::cli::AddScenesCommands(app, zsn::cli::WriteFirstPersonView);
  zsn::cli::AddSimCommands(app);
  zsn::cli::AddBenchCommands(app);
  CLI::App* train = app.add_subcommand("train", "train the learned parts (reproduces the shipped weights)");
  train->require_subcommand(1);
  CLI::App* eval = app.add_subcommand("eval", "evaluate the learned parts on held-out data");
  eval->require_subcommand(1);
  zsn::cli::AddSbertCommands(*train, *eval);
  zsn::cli::AddDiffusionCommands(*train, *eval);
  zsn::cli::AddEamCommands(*train, *eval);
  zsn::cli::AddReasoningCommands(app, *train);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const zsn::Error& e) {
    std::cerr << "zsonbench: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "zsonbench: unexpected error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
