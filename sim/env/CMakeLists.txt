find_package(ZLIB REQUIRED)
zsn_module(NAME sim_env
  SOURCES scene_model.cc episode.cc habitat_episodes.cc env.cc
  DEPS zsn::sim::api zsn::sim::nav zsn::sim::perception zsn::sim::physics zsn::sim::render zsn::scenes::mesh
  PRIVATE_DEPS ZLIB::ZLIB nlohmann_json::nlohmann_json)
