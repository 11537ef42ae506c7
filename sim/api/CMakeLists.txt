find_package(Eigen3 REQUIRED NO_MODULE)
zsn_module(NAME sim_api
  SOURCES taxonomy.cc types.cc grid_search.cc file_io.cc
  DEPS spdlog::spdlog Eigen3::Eigen OpenCV::core)
