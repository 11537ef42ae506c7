// `zsonbench eval eam` (the EAM's component validation, benchmark/harness/eam_eval.h) and
// `zsonbench train visual-room` (the GLIP-EAM ablation's frame classifier).
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddEamCommands(CLI::App& train, CLI::App& eval);

}  // namespace zsn::cli
