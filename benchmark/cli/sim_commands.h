// `zsonbench episodes make`, `zsonbench render`, `zsonbench drive`.
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddSimCommands(CLI::App& app);

}  // namespace zsn::cli
