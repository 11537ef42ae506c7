zsn_test(NAME anywhere_test SOURCES anywhere_test.cc DEPS zsn::sim::api LABELS integration)
add_dependencies(anywhere_test zsonbench)
target_compile_definitions(anywhere_test PRIVATE ZSN_CLI="$<TARGET_FILE:zsonbench>" ZSN_CMAKE="${CMAKE_COMMAND}"
  ZSN_BUILD_DIR="${CMAKE_BINARY_DIR}")
