zsn_module(NAME scenes_mesh
  SOURCES house_mesh.cc scene_file.cc furniture_models.cc
  DEPS zsn::scenes::layout zsn::scenes::topdown zsn::scenes::procgen
  PRIVATE_DEPS assimp::assimp meshoptimizer::meshoptimizer PkgConfig::LIBZIP)
