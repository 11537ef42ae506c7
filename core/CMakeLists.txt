# The ground floor every part builds on (no other zsonbench module below it):
# errors and checks, the seeded Rng, logging, file I/O, the canonical
# taxonomies, the grid search, the shipped files' lookup, parameters declared
# once and the registries of parts by name.
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(zsn_core STATIC taxonomy.cc grid_search.cc file_io.cc shipped.cc params.cc)
add_library(zsn::core ALIAS zsn_core)
target_include_directories(zsn_core PUBLIC ${ZSN_SOURCE_ROOT})
target_compile_options(zsn_core PRIVATE -Wall -Wextra)
target_link_libraries(zsn_core PUBLIC spdlog::spdlog Eigen3::Eigen OpenCV::core)
target_compile_definitions(zsn_core PRIVATE ZSN_SOURCE_DIR="${ZSN_SOURCE_ROOT}")
