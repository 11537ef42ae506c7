find_package(Eigen3 REQUIRED NO_MODULE)
zsn_module(NAME scenes_layout
  SOURCES layout.cc layout_json.cc
  DEPS zsn::core Eigen3::Eigen nlohmann_json::nlohmann_json)
