add_subdirectory(metrics)
add_subdirectory(cli)
add_subdirectory(micro)
