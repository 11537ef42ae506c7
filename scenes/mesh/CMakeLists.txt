zsn_module(NAME scenes_mesh
  SOURCES house_mesh.cc scene_file.cc
  DEPS zsn::scenes::layout zsn::scenes::topdown
  PRIVATE_DEPS assimp::assimp)
