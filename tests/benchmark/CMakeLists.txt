add_subdirectory(metrics)
add_subdirectory(harness)
add_subdirectory(cli)
