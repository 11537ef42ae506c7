zsn_test(NAME furnisher_test SOURCES furnisher_test.cc DEPS zsn::scenes::furnish)
zsn_test(NAME priors_test SOURCES priors_test.cc DEPS zsn::scenes::furnish)
