zsn_test(NAME runner_test SOURCES runner_test.cc DEPS zsn::benchmark::harness LABELS integration)
zsn_test(NAME run_episode_test SOURCES run_episode_test.cc DEPS zsn::benchmark::harness LABELS integration)
zsn_test(NAME build_info_test SOURCES build_info_test.cc DEPS zsn::benchmark::harness)
zsn_test(NAME paired_test SOURCES paired_test.cc DEPS zsn::benchmark::harness)
