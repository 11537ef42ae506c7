// `zsonbench scenes ...`: import, generate, furnish, show and build house datasets.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace zsn::cli {

// Writes a first-person picture of a scene file (the simulator's renderer),
// for the quickstart; may be empty.
using ViewWriter = std::function<void(const std::string& scene, const std::string& png)>;

void AddScenesCommands(CLI::App& app, const ViewWriter& view);

}  // namespace zsn::cli
