// `zsonbench scenes ...`: import, generate, furnish, show and build house datasets.
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddScenesCommands(CLI::App& app);

}  // namespace zsn::cli
