zsn_test(NAME instance_detector_test SOURCES instance_detector_test.cc DEPS zsn::sim::perception)
