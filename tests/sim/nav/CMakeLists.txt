zsn_test(NAME nav_grid_test SOURCES nav_grid_test.cc DEPS zsn::sim::nav)
zsn_test(NAME reachability_test SOURCES reachability_test.cc DEPS zsn::sim::nav)
