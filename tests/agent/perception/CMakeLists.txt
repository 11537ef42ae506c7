zsn_test(NAME detector_test SOURCES detector_test.cc DEPS zsn::agent::perception)
