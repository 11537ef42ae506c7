zsn_test(NAME r2v_importer_test SOURCES r2v_importer_test.cc DEPS zsn::scenes::r2v)
