zsn_test(NAME taxonomy_test SOURCES taxonomy_test.cc DEPS zsn::sim::api)
