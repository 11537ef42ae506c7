find_package(Torch REQUIRED)
zsn_module(NAME agent_sbert
  SOURCES tokenizer.cc safetensors.cc bert.cc vocab.cc wordnet.cc rooms.cc classifier.cc train.cc
  DEPS zsn::sim::api
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
