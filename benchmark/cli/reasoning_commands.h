// `zsonbench train commonsense` (the embedded reasoner's tables, counted from
// ../shared/data) and `zsonbench reason` (one question to a reasoner from the
// command line: what the embedded reasoner thinks, or whether an endpoint
// answers).
#pragma once

#include <CLI/CLI.hpp>

namespace zsn::cli {

void AddReasoningCommands(CLI::App& app, CLI::App& train);

}  // namespace zsn::cli
