zsn_test(NAME eam_test SOURCES eam_test.cc DEPS zsn::agent::eam)
zsn_test(NAME plan_window_test SOURCES plan_window_test.cc DEPS zsn::agent::eam)
zsn_test(NAME room_classifiers_test SOURCES room_classifiers_test.cc DEPS zsn::agent::eam)
zsn_test(NAME visual_room_test SOURCES visual_room_test.cc DEPS zsn::agent::eam)
