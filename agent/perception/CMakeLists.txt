find_package(Eigen3 REQUIRED NO_MODULE)
zsn_module(NAME agent_perception
  SOURCES detector.cc
  DEPS zsn::sim::api Eigen3::Eigen)
