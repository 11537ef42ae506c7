find_package(octomap REQUIRED)
zsn_module(NAME agent_mapping
  SOURCES occupancy_map.cc frontiers.cc object_map.cc
  DEPS zsn::sim::api zsn::agent::perception OpenCV::core OpenCV::imgproc
  PRIVATE_DEPS ${OCTOMAP_LIBRARIES})
target_include_directories(zsn_agent_mapping PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(zsn_agent_mapping PRIVATE ZSN_OCTOMAP_VERSION="${octomap_VERSION}")
