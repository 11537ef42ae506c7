zsn_test(NAME taxonomy_test SOURCES taxonomy_test.cc DEPS zsn::core)
zsn_test(NAME grid_search_test SOURCES grid_search_test.cc DEPS zsn::core)
zsn_test(NAME file_io_test SOURCES file_io_test.cc DEPS zsn::core)
zsn_test(NAME params_test SOURCES params_test.cc DEPS zsn::core)
