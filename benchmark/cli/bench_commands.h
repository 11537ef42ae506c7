// `zsonbench run`, `merge`, `plot`, `show`, `policies`: the benchmark harness.
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddBenchCommands(CLI::App& app);

}  // namespace zsn::cli
