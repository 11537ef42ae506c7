#include "benchmark/cli/scenes_commands.h"

#include <iostream>

#include "scenes/layout/layout_json.h"

namespace zsn::cli {

void AddScenesCommands(CLI::App& app) {
  CLI::App* scenes = app.add_subcommand("scenes", "make, import, check and draw houses");
  scenes->require_subcommand(1);

  auto* check = scenes->add_subcommand("check", "read a layout file strictly and print a summary");
  static std::string path;
  check->add_option("LAYOUT", path, "a .layout.json file")->required();
  check->callback([] {
    const scenes::Layout layout = scenes::ReadLayoutFile(path);
    std::cout << layout.name << ": " << layout.rooms.size() << " rooms, " << layout.doors.size()
              << " doors, " << layout.objects.size() << " objects, "
              << scenes::FloorArea(layout) << " m2\n";
  });
}

}  // namespace zsn::cli
