zsn_test(NAME path_planner_test SOURCES path_planner_test.cc DEPS zsn::agent::planning)
zsn_test(NAME path_follower_test SOURCES path_follower_test.cc DEPS zsn::agent::planning)
zsn_test(NAME grid_planner_test SOURCES grid_planner_test.cc DEPS zsn::agent::planning OpenCV::imgproc)
zsn_test(NAME field_follower_test SOURCES field_follower_test.cc DEPS zsn::agent::planning)
