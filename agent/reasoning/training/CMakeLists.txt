zsn_module(NAME agent_reasoning_training
  SOURCES count_commonsense.cc
  DEPS zsn::agent::reasoning
  PRIVATE_DEPS zsn::agent::sbert nlohmann_json::nlohmann_json)
