add_executable(zsonbench main.cc scenes_commands.cc sim_commands.cc bench_commands.cc sbert_commands.cc diffusion_commands.cc eam_commands.cc reasoning_commands.cc)
target_compile_options(zsonbench PRIVATE -Wall -Wextra)
target_compile_definitions(zsonbench PRIVATE
  ZSN_VERSION="${PROJECT_VERSION}" ZSN_SOURCE_DIR="${ZSN_SOURCE_ROOT}")
target_include_directories(zsonbench PRIVATE ${ZSN_SOURCE_ROOT})
target_link_libraries(zsonbench PRIVATE CLI11::CLI11 zsn::scenes::layout zsn::scenes::grid zsn::scenes::dataset zsn::scenes::topdown zsn::scenes::procgen zsn::scenes::furnish zsn::scenes::mesh zsn::sim::env zsn::agent::policies zsn::benchmark::metrics zsn::benchmark::harness zsn::agent::sbert zsn::agent::diffusion zsn::agent::diffusion_training zsn::agent::eam_training zsn::agent::reasoning zsn::agent::reasoning_training OpenCV::imgcodecs OpenCV::imgproc)
