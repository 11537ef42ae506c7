zsn_test(NAME layout_test SOURCES layout_test.cc DEPS zsn::scenes::layout)
zsn_test(NAME layout_json_test SOURCES layout_json_test.cc DEPS zsn::scenes::layout)
