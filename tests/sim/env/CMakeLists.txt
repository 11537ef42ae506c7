zsn_test(NAME env_test SOURCES env_test.cc DEPS zsn::sim::env)
zsn_test(NAME episode_test SOURCES episode_test.cc DEPS zsn::sim::env zsn::scenes::procgen zsn::scenes::furnish)
zsn_test(NAME habitat_episodes_test SOURCES habitat_episodes_test.cc DEPS zsn::sim::env zsn::scenes::procgen zsn::scenes::furnish)
