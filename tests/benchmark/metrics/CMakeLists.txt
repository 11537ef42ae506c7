zsn_test(NAME metrics_test SOURCES metrics_test.cc DEPS zsn::benchmark::metrics)
zsn_test(NAME room_map_metrics_test SOURCES room_map_metrics_test.cc DEPS zsn::benchmark::metrics)
zsn_test(NAME clustered_test SOURCES clustered_test.cc DEPS zsn::benchmark::metrics)
zsn_test(NAME failure_reasons_test SOURCES failure_reasons_test.cc DEPS zsn::benchmark::metrics)
