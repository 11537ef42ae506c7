zsn_test(NAME tokenizer_test SOURCES tokenizer_test.cc DEPS zsn::agent::sbert)
zsn_test(NAME safetensors_test SOURCES safetensors_test.cc DEPS zsn::agent::sbert zsn::scenes::layout)
zsn_test(NAME bert_test SOURCES bert_test.cc DEPS zsn::agent::sbert zsn::scenes::layout)
