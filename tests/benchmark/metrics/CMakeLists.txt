zsn_test(NAME metrics_test SOURCES metrics_test.cc DEPS zsn::benchmark::metrics)
