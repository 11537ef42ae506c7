zsn_test(NAME runner_test SOURCES runner_test.cc DEPS zsn::benchmark::harness LABELS integration)
