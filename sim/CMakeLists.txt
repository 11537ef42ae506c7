add_subdirectory(api)
add_subdirectory(render)
add_subdirectory(physics)
add_subdirectory(nav)
