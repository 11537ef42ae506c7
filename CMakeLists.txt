cmake_minimum_required(VERSION 3.25)
project(zsonbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(ZSN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ZSN_FUZZ "Build the libFuzzer targets (clang) with ASan and UBSan instead of the tests" OFF)
if(ZSN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ZSN_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  set(ZSN_BUILD_TESTS OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/zsn_module.cmake)

# Shared third-party packages (Debian, installed by .ci/install).
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
include(cmake/OpenCVParts.cmake)
find_package(assimp REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)  # the CMake config wants libzip-tools
find_package(tomlplusplus REQUIRED)
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
find_package(MPI REQUIRED COMPONENTS CXX)  # zsonbench run --mpi (OpenMPI)

if(ZSN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()

# The source root, so includes read "scenes/layout/layout.h".
set(ZSN_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
# The git revision for run records, read at every build (not at configure):
# a generated source behind benchmark/harness/build_info.h.
set(ZSN_GIT_REVISION_SOURCE ${CMAKE_BINARY_DIR}/generated/git_revision.cc)
add_custom_target(zsn_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${ZSN_GIT_REVISION_SOURCE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${ZSN_GIT_REVISION_SOURCE}
  COMMENT "git revision")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(scenes)
add_subdirectory(agent)
add_subdirectory(benchmark)
if(ZSN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ZSN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# cmake --install build --prefix PREFIX: the command in PREFIX/bin, the files
# it ships (models, prompts, tables, priors, recipes, suites) in
# PREFIX/share/zsonbench, where it finds them (core/shipped.h).
install(TARGETS zsonbench RUNTIME DESTINATION bin)
foreach(dir agent/sbert/models agent/diffusion/models agent/eam/models agent/reasoning/models agent/reasoning/prompts
        scenes/recipes benchmark/suites)
  get_filename_component(parent ${dir} DIRECTORY)
  install(DIRECTORY ${dir} DESTINATION share/zsonbench/${parent})
endforeach()
install(FILES scenes/furnish/priors.json DESTINATION share/zsonbench/scenes/furnish)
