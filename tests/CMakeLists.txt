include(GoogleTest)
add_subdirectory(sim)
add_subdirectory(scenes)
add_subdirectory(benchmark)
