zsn_module(NAME benchmark_harness
  SOURCES suite.cc run_episode.cc coverage.cc eam_eval.cc results.cc runner.cc plots.cc show.cc
  DEPS zsn::benchmark::metrics zsn::agent::policies zsn::sim::env zsn::scenes::dataset zsn::scenes::topdown
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS tomlplusplus::tomlplusplus)
target_compile_definitions(zsn_benchmark_harness PRIVATE ZSN_GIT_REVISION="${ZSN_GIT_REVISION}"
  ZSN_VERSION="${PROJECT_VERSION}")
