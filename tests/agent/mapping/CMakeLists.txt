zsn_test(NAME occupancy_map_test SOURCES occupancy_map_test.cc DEPS zsn::agent::mapping zsn::sim::env
         zsn::scenes::procgen zsn::scenes::furnish)
zsn_test(NAME object_map_test SOURCES object_map_test.cc DEPS zsn::agent::mapping)
zsn_test(NAME frontiers_test SOURCES frontiers_test.cc DEPS zsn::agent::mapping)
