zsn_test(NAME rplan_importer_test SOURCES rplan_importer_test.cc DEPS zsn::scenes::rplan zsn::sim::nav)
