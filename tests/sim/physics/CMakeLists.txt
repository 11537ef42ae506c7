zsn_test(NAME robot_world_test SOURCES robot_world_test.cc DEPS zsn::sim::physics zsn::scenes::grid zsn::scenes::procgen zsn::scenes::furnish)
