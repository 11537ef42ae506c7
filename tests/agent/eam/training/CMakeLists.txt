zsn_test(NAME visual_train_test SOURCES visual_train_test.cc DEPS zsn::agent::eam_training)
