add_subdirectory(perception)
add_subdirectory(mapping)
add_subdirectory(planning)
add_subdirectory(policies)
