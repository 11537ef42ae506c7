zsn_test(NAME house_generator_test SOURCES house_generator_test.cc DEPS zsn::scenes::procgen)
