find_package(ompl REQUIRED)
zsn_module(NAME agent_planning
  SOURCES path_planner.cc path_follower.cc grid_planner.cc field_follower.cc tsp.cc
  DEPS zsn::sim::api OpenCV::core
  PRIVATE_DEPS ${OMPL_LIBRARIES})
target_include_directories(zsn_agent_planning PRIVATE ${OMPL_INCLUDE_DIRS})
