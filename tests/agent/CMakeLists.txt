add_subdirectory(perception)
add_subdirectory(mapping)
