// `zsonbench episodes make`, `zsonbench render`, `zsonbench drive`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace zsn::cli {

void AddSimCommands(CLI::App& app);

// A 640x480 RGB view from the middle of the scene's largest room, as PNG.
void WriteFirstPersonView(const std::string& scene, const std::string& png);

}  // namespace zsn::cli
