// `zsonbench train diffusion` and `zsonbench eval inpaint`.
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddDiffusionCommands(CLI::App& train, CLI::App& eval);

}  // namespace zsn::cli
