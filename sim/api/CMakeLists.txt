zsn_module(NAME sim_api
  SOURCES types.cc
  DEPS zsn::core)
