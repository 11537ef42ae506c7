zsn_module(NAME benchmark_harness
  SOURCES suite.cc runner.cc
  DEPS zsn::benchmark::metrics zsn::agent::policies zsn::sim::env zsn::scenes::dataset
  PRIVATE_DEPS tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(zsn_benchmark_harness PRIVATE ZSN_GIT_REVISION="${ZSN_GIT_REVISION}")
