zsn_test(NAME evaluate_test SOURCES evaluate_test.cc DEPS zsn::agent::diffusion_training)
zsn_test(NAME plan_pairs_test SOURCES plan_pairs_test.cc DEPS zsn::agent::diffusion_training)
