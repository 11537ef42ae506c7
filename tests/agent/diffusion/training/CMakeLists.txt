zsn_test(NAME evaluate_test SOURCES evaluate_test.cc DEPS zsn::agent::diffusion_training)
