find_package(Eigen3 REQUIRED NO_MODULE)
zsn_module(NAME sim_api
  SOURCES taxonomy.cc types.cc grid_search.cc file_io.cc shipped.cc params.cc
  DEPS spdlog::spdlog Eigen3::Eigen OpenCV::core)
target_compile_definitions(zsn_sim_api PRIVATE ZSN_SOURCE_DIR="${ZSN_SOURCE_ROOT}")
