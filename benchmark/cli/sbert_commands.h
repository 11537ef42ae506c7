// `zsonbench train sbert` and `zsonbench eval sbert`.
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddSbertCommands(CLI::App& train, CLI::App& eval);

}  // namespace zsn::cli
