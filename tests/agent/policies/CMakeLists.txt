zsn_test(NAME frontier_policy_test SOURCES frontier_policy_test.cc DEPS zsn::agent::policies zsn::sim::env zsn::benchmark::metrics
         zsn::scenes::procgen zsn::scenes::furnish LABELS integration)
zsn_test(NAME navigation_loop_test SOURCES navigation_loop_test.cc DEPS zsn::agent::policies zsn::sim::env
         LABELS integration)
zsn_test(NAME mhr_policy_test SOURCES mhr_policy_test.cc DEPS zsn::agent::policies zsn::sim::env zsn::benchmark::metrics
         zsn::scenes::procgen zsn::scenes::furnish cpp-httplib LABELS integration)
zsn_test(NAME esc_policy_test SOURCES esc_policy_test.cc DEPS zsn::agent::policies)
# Its own executable: its fakes are added before anything uses the registries.
zsn_test(NAME parts_test SOURCES parts_test.cc DEPS zsn::agent::policies zsn::sim::env zsn::scenes::furnish
         LABELS integration)
