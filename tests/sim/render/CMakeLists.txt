zsn_test(NAME renderer_test SOURCES renderer_test.cc DEPS zsn::sim::render zsn::scenes::mesh
         zsn::scenes::procgen zsn::scenes::furnish)
