find_package(benchmark REQUIRED)
add_executable(sim_bench sim_bench.cc)
target_compile_options(sim_bench PRIVATE -Wall -Wextra)
target_include_directories(sim_bench PRIVATE ${ZSN_SOURCE_ROOT})
target_link_libraries(sim_bench PRIVATE benchmark::benchmark zsn::sim::env zsn::sim::render zsn::scenes::furnish
                      zsn::scenes::mesh zsn::scenes::procgen)

add_executable(agent_bench agent_bench.cc)
target_compile_options(agent_bench PRIVATE -Wall -Wextra)
target_include_directories(agent_bench PRIVATE ${ZSN_SOURCE_ROOT})
target_link_libraries(agent_bench PRIVATE benchmark::benchmark zsn::agent::policies zsn::agent::reasoning zsn::agent::eam zsn::agent::sbert zsn::agent::mapping zsn::sim::env
                      zsn::scenes::furnish zsn::scenes::mesh zsn::scenes::procgen)

add_executable(sbert_bench sbert_bench.cc)
target_compile_options(sbert_bench PRIVATE -Wall -Wextra)
target_include_directories(sbert_bench PRIVATE ${ZSN_SOURCE_ROOT})
target_link_libraries(sbert_bench PRIVATE benchmark::benchmark zsn::agent::sbert)

add_executable(diffusion_bench diffusion_bench.cc)
target_compile_options(diffusion_bench PRIVATE -Wall -Wextra)
target_include_directories(diffusion_bench PRIVATE ${ZSN_SOURCE_ROOT})
target_link_libraries(diffusion_bench PRIVATE benchmark::benchmark zsn::agent::diffusion_training zsn::scenes::procgen)
