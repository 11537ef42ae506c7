zsn_module(NAME benchmark_harness
  SOURCES suite.cc oracles.cc run_episode.cc target_sightings.cc coverage.cc machine_info.cc eam_eval.cc eam_protocol.cc inpainter_pairs.cc results.cc taxonomy.cc controls.cc decisions.cc calibration.cc paired.cc progress.cc row_settings.cc runner.cc mpi_runner.cc plots.cc report.cc show.cc tables.cc
    ${ZSN_GIT_REVISION_SOURCE}
  DEPS zsn::benchmark::metrics zsn::agent::policies zsn::agent::eam zsn::agent::diffusion_training zsn::agent::mapping zsn::agent::planning zsn::agent::sbert
    zsn::sim::env zsn::sim::physics zsn::sim::render zsn::scenes::mesh zsn::scenes::dataset zsn::scenes::topdown
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS tomlplusplus::tomlplusplus MPI::MPI_CXX OpenCV::videoio)
set_source_files_properties(${ZSN_GIT_REVISION_SOURCE} PROPERTIES GENERATED TRUE)
add_dependencies(zsn_benchmark_harness zsn_git_revision)
target_compile_definitions(zsn_benchmark_harness PRIVATE ZSN_VERSION="${PROJECT_VERSION}")
