zsn_module(NAME sim_api
  SOURCES taxonomy.cc
  DEPS spdlog::spdlog)
