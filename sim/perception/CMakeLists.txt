find_package(Eigen3 REQUIRED NO_MODULE)
zsn_module(NAME sim_perception
  SOURCES instance_detector.cc
  DEPS zsn::sim::api Eigen3::Eigen)
