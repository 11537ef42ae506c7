// `zsonbench eval eam`: the EAM's component validation (benchmark/harness/eam_eval.h).
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddEamCommands(CLI::App& eval);

}  // namespace zsn::cli
