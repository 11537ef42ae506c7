# The agent-wide interface types (header only): what every agent part and the
# harness share without depending on one another's modules.
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(zsn_agent_api INTERFACE)
add_library(zsn::agent::api ALIAS zsn_agent_api)
target_include_directories(zsn_agent_api INTERFACE ${ZSN_SOURCE_ROOT})
target_link_libraries(zsn_agent_api INTERFACE Eigen3::Eigen)
